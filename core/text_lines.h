// A YAML text seen as lines, for patching it in place (core/text_patch): where a located value starts and
// ends, how lines are indented, which lines are blank or only a comment. It reads the text the way YAML
// lays it out, without parsing it again: the places come from the values yaml-cpp read from it.
#pragma once

#include "source_loc.h"

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tp {

enum class Quote { Plain, Single, Double };

// A scalar written over several lines: plain (its lines joined by spaces), literal `|` (its lines as they
// are) or folded `>` (joined by spaces), each line's text in `lines`.
struct ScalarLines {
    char style = 0;                                         // 0 plain, '|' or '>'
    char chomp = 0;                                         // a block scalar's '-' (strip) or 0 (clip)
    std::vector<std::pair<std::size_t, std::size_t>> lines; // each line's text: [begin, end) of the text
    std::string indent;                                     // the indentation of the lines after the first
};

class TextLines {
  public:
    explicit TextLines(const std::string& text);

    const std::string& text() const { return text_; }
    // "\r\n" when the file's lines end so, else "\n".
    const std::string& eol() const { return eol_; }
    std::size_t lineCount() const { return starts_.size(); }
    // Lines are 0-based here (SourceLoc's are 1-based).
    std::size_t lineBegin(std::size_t line) const { return starts_[line]; }
    // Just before the line's end ("\n" or "\r\n"), or the end of the text.
    std::size_t lineEnd(std::size_t line) const;
    // The next line's first byte (the end of the text for the last line).
    std::size_t nextLine(std::size_t line) const;
    std::size_t lineOf(std::size_t offset) const;
    std::size_t columnOf(std::size_t offset) const { return offset - starts_[lineOf(offset)]; }
    int indent(std::size_t line) const;
    bool isBlank(std::size_t line) const;
    bool isComment(std::size_t line) const; // the first character that is not a space is `#`
    bool isContent(std::size_t line) const { return !isBlank(line) && !isComment(line); }
    // The line starts, after its indentation, with a sequence dash (`- ` or a lone `-`).
    bool startsWithDash(std::size_t line) const;

    std::optional<std::size_t> offset(const SourceLoc& loc) const;
    // Past the spaces and tabs from `o` on its line.
    std::size_t skipSpaces(std::size_t o) const;

    // Where the scalar read as `was` and written at `o` ends, and how it is quoted; nullopt when the text
    // there is not simply that scalar (escapes, folding over lines, a block scalar).
    std::optional<std::pair<std::size_t, Quote>> scalarSpan(std::size_t o, const std::string& was) const;
    // The lines of the scalar read as `was` that starts at `o` (a block scalar's header), when it spans
    // lines and reads back simply from them: a plain scalar, a literal one, a folded one without blank or
    // more indented lines; nullopt otherwise (escapes, `|+`, an indentation indicator). `parentCol`: the
    // column of its key or dash (a block scalar's lines are deeper).
    std::optional<ScalarLines> scalarLines(std::size_t o, int parentCol, const std::string& was) const;
    // The block scalar whose header is at `o`: past its indicators (a comment may follow them), and past
    // its last line.
    std::optional<std::pair<std::size_t, std::size_t>> blockScalarSpan(std::size_t o, int parentCol) const;
    // Only spaces before `o` on its line.
    bool startsLine(std::size_t o) const;
    // Past the `]` or `}` closing the flow collection that opens at `o`.
    std::optional<std::size_t> flowEnd(std::size_t o) const;
    // Past `~`, `null`, `Null` or `NULL` at `o`.
    std::optional<std::size_t> nullWordEnd(std::size_t o) const;

    // The last line of the block entry or item written at (`line`, column `col`): the lines after it up to
    // the next one at column `col` or less, without the blank lines and shallower comments at its end.
    // `from`: the line to scan from (where a multi-line flow value ends). `dashContinues`: a map entry
    // whose list items may sit at its own column (`key:\n- a`).
    std::size_t regionEnd(std::size_t from, int col, bool dashContinues) const;
    // The first of the comment lines directly above `line` at column `col` or deeper (or `line`): the
    // comment that belongs to what is written there; deeper ones right after the body of what is above
    // are that one's (regionEnd). The comment lines that open the file are the file's (`fileHeader`), not
    // its first key's.
    std::size_t attachedStart(std::size_t line, int col, bool fileHeader = true) const;

  private:
    // A block scalar's header at `o`: its style, chomping and where its first line is looked for.
    struct BlockHeader {
        char style = 0, chomp = 0;
        std::size_t end = 0; // past the indicators
    };
    std::optional<BlockHeader> blockHeader(std::size_t o) const;
    // The first and last of the block scalar's lines (first > last: none) below the header's line.
    std::pair<std::size_t, std::size_t> blockLines(std::size_t headerLine, int parentCol) const;
    // The text of a line after `o`, without the spaces and the comment at its end.
    std::size_t plainLineEnd(std::size_t o) const;

    const std::string& text_;
    std::vector<std::size_t> starts_;
    std::string eol_ = "\n";
};

} // namespace tp
