// Structured edits as patches of the text the user wrote (issue 10, first step): when an edit changes only
// scalars (values and keys, such as a rename with its references, a changed type or expression), each
// changed scalar is rewritten in place and every other byte of the file stays as it was: comments, blank
// lines, flow or block style, quoting, indentation, line ends. Any other edit (entries added, removed or
// moved) is not a patch: the caller writes the document in the canonical style, as before.
#pragma once

#include "document.h"

#include <optional>
#include <string>

namespace tp {

// `text` is what `before` was read from. The text of `after` made by rewriting only the scalars that
// differ, or nullopt when the documents differ otherwise or a scalar cannot be rewritten in place (a block
// scalar `|`, a plain scalar over several lines, a place that does not hold the text read there).
std::optional<std::string> patchScalars(const std::string& text, const Document& before,
                                        const Document& after);

} // namespace tp
