// The display-only document a template's tab draws (TemplateTab): the template's node collection as
// written (`$name`, `~mask`, plain names), rooted at `$name`, plus one placeholder node per argument slot
// the collection uses as a node (`$child` in a children list, or passed as a node argument to a templated
// node), marked `class: placeholder` so that the canvas draws it as a stand-in. The document's imports
// and own templates come along, so that templated nodes inside the collection draw as they expand.
#pragma once

#include "document.h"
#include "template_library.h"

#include <string>
#include <vector>

namespace tp::ui {

inline constexpr const char* kPlaceholderClass = "placeholder";

struct TemplatePreview {
    std::string yaml;                      // load it into a DocumentSession
    std::vector<std::string> placeholders; // `$child`, ... in order of first use
    bool hasNameNode = false;              // the collection has its `$name` node
    bool hasUnpack = false;                // some nodes come from `unpack` and are not drawn
};

// `t` is the template as `host` (the document being edited) sees it; `library` resolves the templated
// nodes inside it (which of their arguments are nodes).
TemplatePreview makeTemplatePreview(const TemplateDecl& t, const Document& host,
                                    const TemplateLibrary& library);

} // namespace tp::ui
