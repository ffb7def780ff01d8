// Structured edits as patches of the text the user wrote (issue 10): only the spans that hold what changed
// are rewritten; every other byte stays as it was: comments, blank lines, flow or block style, quoting, key
// order, indentation, line ends. A changed scalar is rewritten in place in its own quoting (one over
// lines, plain, `|` or `>`, keeps its lines where their text did not change); a removed entry or item goes
// with the comment lines directly above it and the one at its end, and one that moves within its map or
// list takes them along; new entries and items are written in the style of their neighbours (flow among
// flow, one a line where the neighbours are, block among block, with the file's indentation and
// blank-line spacing). The comment lines that open the file stay at its top.
#pragma once

#include "document.h"

#include <optional>
#include <string>

namespace tp {

// `text` is what `before` was read from (its places are the text's). The text of `after` as a patch of
// `text`, or nullopt when some change cannot be placed in the text (the caller writes the canonical
// style). The patch is made from the places alone: readsAsDocument checks it. `pasted`: the text that new
// declarations of `after` were read from (pasteSubtree keeps their places in it): they are written as it
// has them, comment lines above them and at their end included, renamed where the paste renamed them.
std::optional<std::string> patchDocument(const std::string& text, const Document& before,
                                         const Document& after, const std::string* pasted = nullptr);

// Whether `text` reads back as `doc` (Document::operator==).
bool readsAsDocument(const std::string& text, const Document& doc);

// The text of `after`: the patch when it reads back as `after`, else the canonical style (saveDocument).
// `*patched` (when not null) says which.
std::string editedText(const std::string& text, const Document& before, const Document& after,
                       bool* patched = nullptr);

} // namespace tp
