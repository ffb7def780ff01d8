// Node declarations as the file writes them, for the clipboard: a cut or copied subtree carries its
// comments and layout, and pasting it writes them again (core/text_patch).
#pragma once

#include "document.h"

#include <optional>
#include <string>
#include <vector>

namespace tp {

// The declarations of `names` (in that order, from `nodes`, whose places are in `text`): each one's lines
// with the comment lines directly above it, moved to column 0, with "\n" line ends. nullopt when one has no
// place in `text` or the lines do not read back as the declarations (the caller writes subtreeToYaml's).
std::optional<std::string> declarationsText(const std::string& text, const std::vector<NodeDecl>& nodes,
                                            const std::vector<std::string>& names);

} // namespace tp
