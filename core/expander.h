// Template expansion (SPEC §6) and tree linking: turns a Document into the Tree of primary nodes that
// runs, with an instance record for every templated node.
#pragma once

#include "diagnostics.h"
#include "document.h"
#include "input_limits.h"
#include "template_library.h"
#include "tree.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace tp {

class ExpansionCache;

struct ExpandOptions {
    std::size_t maxNodes = inputLimits().maxNodes;                     // an expansion beyond this is an error
    std::uint64_t maxExpansionBytes = inputLimits().maxExpansionBytes; // text substitution may produce
    int maxDepth = 64; // templates nested deeper than this are "recursion without end"
    // Expansions of the last build (the GUI's edits): taken instead of substituted again. Unused when
    // another build holds it.
    ExpansionCache* cache = nullptr;
};

Tree expandDocument(const Document& doc, const Library& lib, Diagnostics& diags,
                    const ExpandOptions& opt = {});
// The same, dropping each templated node declaration's fields once it is expanded (its name and place
// stay): for a build that does not keep the declarations (BuildOptions::keepNodeDecls). No cache.
Tree expandDocumentDroppingDecls(Document& doc, const Library& lib, Diagnostics& diags,
                                 const ExpandOptions& opt = {});

// Fields of a templated node that are not arguments.
bool isViewField(std::string_view key);

// One templated node expanded one level deep, as expandDocument does it (SPEC §6.1, §6.3).
struct InstanceExpansion {
    std::vector<Value::Entry> nodes; // `nodes`, then each `unpack` section, substituted; the instance's
                                     // view fields (hide, color, ...) are on its `$name` node; nested
                                     // templated nodes stay templated, with substituted arguments
    std::vector<Value::Entry> vars;  // the template's `vars` and unpacked `vars`, substituted
    Value viewChildren;              // the template's `children`, substituted
    std::uint64_t textBytes = 0;     // of the node collection's names and texts (the expansion's limit)
};

// Binds the arguments of templated node `name` (its fields `body`, at `loc`) to template `t` and
// substitutes its node collection. False, with the errors in `diags`, when expandDocument would fail too.
bool expandInstanceOnce(const std::string& name, const SourceLoc& loc, const Value& body,
                        const TemplateDecl& t, Diagnostics& diags, InstanceExpansion& out);

} // namespace tp
