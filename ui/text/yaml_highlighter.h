// Syntax colours for the YAML text pane: plain YAML (keys, strings, numbers, comments, anchors, document
// markers) plus what a behavior tree file means by its values — node types, `t/NAME` templated types,
// state words, `__STATE__name` references and the template substitutions `$arg` and `~x`.
//
// One line at a time, like QSyntaxHighlighter wants; the block state carries what spans lines (a block
// scalar's indentation, an open quote, the depth of a flow collection), so editing a line rehighlights
// only as far as that state changes.
#pragma once

#include <QString>
#include <QSyntaxHighlighter>
#include <QTextCharFormat>

#include <array>

namespace tp::ui {

class YamlHighlighter : public QSyntaxHighlighter {
    Q_OBJECT
  public:
    enum Kind {
        Key,
        Comment,
        String, // quoted scalars and block scalars (`|`, `>`)
        Number,
        Keyword, // true/false/yes/no/on/off, null/~, and `default` (the S/F/R fallback)
        // State words in the canvas's state colours: SUCCESS, FAILURE, RUNNING, UNDEFINED, and S/F/R as a
        // whole value.
        Success,
        Failure,
        Running,
        Undefined,
        NodeType,      // sequence, selector, fallback, skipper, rssequence, parallel, action, condition
        TemplatedType, // t/NAME, template/NAME
        Substitution,  // $arg, ~x (also inside keys and __STATE__ references)
        StateRef,      // __STATE__name
        Anchor,        // &anchor, *alias, !tag
        DocumentMarker,
        KindCount
    };

    explicit YamlHighlighter(QTextDocument* document);

    // What a token of that kind looks like (readable on the default light palette).
    const QTextCharFormat& formatOf(Kind kind) const { return formats_[kind]; }

    // Index of the `#` that starts a comment on a single line, -1 if none (quotes respected).
    static int commentStart(const QString& line);

  protected:
    void highlightBlock(const QString& text) override;

  private:
    void highlightValue(int start, int length, const QString& text);
    void highlightInner(int start, int length, const QString& text);
    void overlay(int start, int length, Kind kind);

    std::array<QTextCharFormat, KindCount> formats_;
};

} // namespace tp::ui
