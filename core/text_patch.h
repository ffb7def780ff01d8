// Structured edits as patches of the text the user wrote (issue 10): only the spans that hold what changed
// are rewritten; every other byte stays as it was: comments, blank lines, flow or block style, quoting, key
// order, indentation, line ends. A changed scalar is rewritten in place in its own quoting; a removed
// entry or item goes with the comment lines directly above it and the one at its end; new entries and
// items are written in the style of their neighbours (flow among flow, block among block, with the
// file's indentation and blank-line spacing).
#pragma once

#include "document.h"

#include <optional>
#include <string>

namespace tp {

// `text` is what `before` was read from (its places are the text's). The text of `after` as a patch of
// `text`, or nullopt when some change cannot be placed in the text (the caller writes the canonical
// style). The patch is made from the places alone: readsAsDocument checks it.
std::optional<std::string> patchDocument(const std::string& text, const Document& before,
                                         const Document& after);

// Whether `text` reads back as `doc` (Document::operator==).
bool readsAsDocument(const std::string& text, const Document& doc);

// The text of `after`: the patch when it reads back as `after`, else the canonical style (saveDocument).
std::string editedText(const std::string& text, const Document& before, const Document& after);

} // namespace tp
