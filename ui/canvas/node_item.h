// One drawn node of the canvas: a primary node, or a hidden templated node (SPEC §7). A painted box with
// precomputed text, fill by kind and a 3 px border in the state colour; a node not ticked in the shown tick
// keeps its colour but is drawn dimmed with a dashed border. The item only draws: TreeScene owns the
// behaviour (clicks, toggles) and tells it its state.
#pragma once

#include "node_type.h"
#include "state.h"
#include "value.h"

#include <QFont>
#include <QFontMetricsF>
#include <QGraphicsItem>
#include <QPen>
#include <QStringList>

#include <array>
#include <string>

namespace tp::ui {

// Below this zoom the text is unreadable anyway: items draw boxes only, which keeps 20,000 nodes fluid.
inline constexpr double kTextLod = 0.3;

// A font with a fast width: text is measured for every node of every rebuild (20,000 nodes), and shaping
// costs microseconds per string. With kerning off, the sum of the ASCII advances is exact or, with
// ligatures, a little wider: a safe size for a box.
struct NodeFont {
    explicit NodeFont(const QFont& f);
    double width(const QString& text) const;
    // `text`, elided to `maxWidth` when wider.
    QString fit(const QString& text, Qt::TextElideMode mode, double maxWidth) const;

    QFont font;
    QFontMetricsF metrics;
    std::array<double, 128> ascii{};
};

// Fonts, pens and sizes shared by every item of a scene (no per-item or per-paint copies).
struct NodeStyle {
    explicit NodeStyle(const QFont& base);

    NodeFont name, detail, templ;
    QPen namePen, detailPen, templatePen, highlightPen, badgePen;
    QPen placeholderPen, placeholderTextPen; // an argument slot: dashed grey box, grey text
    QPen brokenPen;                          // a child that could not be made: dashed red box
    // The border in a state colour, solid or (not ticked in the shown tick) dashed; shared by the items.
    const QPen& borderPen(State s, bool dimmed) const { return borderPens[static_cast<int>(s) * 2 + dimmed]; }
    std::array<QPen, 8> borderPens;
    double padX = 9, padY = 5, lineGap = 1;
    double radius = 6, border = 3;
    double maxTextWidth = 230; // longer lines are elided or wrapped
    double minWidth = 56;
    double badgeSize = 14;
    double highlightGap = 4; // between the box and the selection outline
};

class NodeItem : public QGraphicsItem {
  public:
    enum class Kind { Node, Instance };
    enum { Type = UserType + 1 };

    // What the scene decided the item shows.
    struct Content {
        Kind kind = Kind::Node;
        int viewIndex = -1;
        int treeNode = -1; // the node whose state it shows (an instance's `$name` node)
        int instance = -1; // Instance: the templated node; Node: -1
        NodeType type = NodeType::Sequence;
        bool viewChild = false;   // a view child of an expanded instance (yellow)
        bool placeholder = false; // an argument slot (`$child`) drawn on a template's tab (TemplateTab)
        bool collapsed = false;   // nothing below it is drawn
        bool broken = false;      // a child that could not be made (Tree::broken): drawn marked as an error
        int hiddenCount = 0;
        QString name;
        QString templateName; // Instance only
        QStringList details;  // leaf expressions or instance arguments, one entry each

        // The same look: kind, type, colours and text (the indices may differ).
        bool looksLike(const Content& o) const;
    };

    // What the content was made from: the node's name and fields, or the instance's name, template and
    // shown arguments. A rebuild that finds them unchanged copies the content instead of making its text.
    struct Source {
        std::string name, templateName;
        Value fields;
    };

    NodeItem(const NodeStyle* style, Content content);

    int type() const override { return Type; }
    // A rebuild keeps the items of the nodes still drawn: the same look takes only the new indices, another
    // look is laid out again (state, highlight and position stay).
    void setContent(Content c);
    bool looksLike(const Content& c) const { return c_.looksLike(c); }
    const Content& content() const { return c_; }
    // Assigned in place: a rebuild of 20,000 items reuses their strings' room instead of allocating.
    void setSource(const std::string& name, const std::string& templateName, const Value& fields) {
        source_.name = name;
        source_.templateName = templateName;
        source_.fields = fields;
    }
    const Source& source() const { return source_; }
    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

    // The box, centred on pos().
    QRectF rect() const { return rect_; }
    Kind kind() const { return c_.kind; }
    int viewIndex() const { return c_.viewIndex; }
    int treeNode() const { return c_.treeNode; }
    const QString& name() const { return c_.name; }
    int instance() const { return c_.instance; }
    NodeType nodeType() const { return c_.type; }
    bool isViewChild() const { return c_.viewChild; }
    bool isPlaceholder() const { return c_.placeholder; }
    bool isCollapsed() const { return c_.collapsed; }
    bool isBroken() const { return c_.broken; }
    int hiddenCount() const { return c_.hiddenCount; }
    const std::array<int, 4>& hiddenStates() const { return hiddenStates_; }
    // The text lines as drawn, top to bottom (the counts line of a collapsed node included).
    QStringList label() const;

    State state() const { return state_; }
    bool isDimmed() const { return dimmed_; }
    QColor borderColor() const { return pen_.color(); }
    QColor fillColor() const { return fill_; }
    bool isHighlighted() const { return highlighted_; }

    // The `+` badge of a hidden templated node, in item coordinates (empty when there is none).
    QRectF badgeRect() const;

    // Returns whether anything changed; then schedules a repaint of the item unless `repaint` is false
    // (the caller repaints many at once).
    bool setState(State s, bool dimmed, bool repaint = true);
    void setHiddenStates(const std::array<int, 4>& counts);
    void setHighlighted(bool on);

  private:
    enum class LineStyle { Name, Detail, Template };
    struct Line {
        QString text;
        LineStyle style;
        QPointF baseline; // left end, item coordinates
    };
    const NodeFont& font(LineStyle s) const;
    void buildLines();
    void paintBadge(QPainter* p) const;
    void paintErrorBadge(QPainter* p) const;
    void paintCounts(QPainter* p) const;
    void updateCountsText();

    const NodeStyle* style_;
    Content c_;
    Source source_;
    std::vector<Line> lines_;
    QRectF rect_;
    double countsBaseline_ = 0;
    QString countsText_;                // "+16"
    std::array<QString, 4> countTexts_; // per state, "" when zero
    std::array<int, 4> hiddenStates_{};
    QColor fill_;
    QPen pen_;
    State state_ = State::Undefined;
    bool dimmed_ = false;
    bool highlighted_ = false;
};

// Joins parts into at most `maxLines` lines no wider than `width`; the last line is elided.
QStringList wrapParts(const QStringList& parts, const NodeFont& font, double width, int maxLines);

} // namespace tp::ui
