// Template expansion (SPEC §6) and tree linking: turns a Document into the Tree of primary nodes that
// runs, with an instance record for every templated node.
#pragma once

#include "diagnostics.h"
#include "document.h"
#include "template_library.h"
#include "tree.h"

#include <cstddef>

namespace tp {

struct ExpandOptions {
    std::size_t maxNodes = 1'000'000; // an expansion beyond this is an error
    int maxDepth = 64;                // templates nested deeper than this are "recursion without end"
};

Tree expandDocument(const Document& doc, const Library& lib, Diagnostics& diags,
                    const ExpandOptions& opt = {});

// Fields of a templated node that are not arguments.
bool isViewField(std::string_view key);

} // namespace tp
