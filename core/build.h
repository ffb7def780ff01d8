// The whole pipeline from a file to something that runs: parse, resolve imports, expand templates,
// compile. Every stage reports into one Diagnostics; a stage that fails leaves the later ones empty.
#pragma once

#include "build_progress.h"
#include "diagnostics.h"
#include "document.h"
#include "expander.h"
#include "program.h"
#include "template_library.h"
#include "tree.h"

#include <iosfwd>
#include <memory>
#include <optional>
#include <string>

namespace tp {

struct BuildOptions {
    bool strict = false; // undeclared variables are errors
    ExpandOptions expand;
    // An input file whose samples replace the document's `samples`: compiled straight from the file, one
    // sample at a time (Build::tree.samples is then null).
    std::string samplesFile;
    std::optional<MemoryKind> memory;  // overrides the document's choice (the CLI's --memory)
    BuildProgress* progress = nullptr; // reading progress and Cancel, for a build off the UI thread
    // False: the document's node declarations are dropped once the tree is expanded, before it compiles
    // (the CLI's validate, run and expand never read them again; a million-node file is then not held
    // twice). Build::document keeps everything else.
    bool keepNodeDecls = true;
    // False: so are the `children` lists in the tree's node fields (TreeNode::children has them; validate
    // and run never write the tree's fields).
    bool keepChildLists = true;
    // False: the program's expressions are checked and dropped (CompileOptions::keepCode); it does not run.
    bool keepCode = true;
    // The last build's compiled expressions (the app's edits): see CompileOptions::cache.
    ExpressionCache* expressionCache = nullptr;
};

struct Build {
    std::optional<Document> document;
    Library library;
    Tree tree;
    Program program;
    MemoryChoice memory; // which memory the program runs on, and why
    Diagnostics diags;

    bool runnable() const { return program.runnable(); }
};

std::unique_ptr<Build> buildFromFile(const std::string& path, const BuildOptions& opt = {});
std::unique_ptr<Build> buildFromText(const std::string& text, const std::string& path,
                                     const BuildOptions& opt = {});
// From a document already in memory (an edited one): no parsing. Its locations are those it carries.
std::unique_ptr<Build> buildFromDocument(Document doc, const BuildOptions& opt = {});

// A template-free document with the same nodes, variables and samples: it loads and runs with the same
// trace as the original.
Document expandedDocument(const Build& build);
// saveDocument(expandedDocument(build)), byte for byte, written a node at a time: what `expand` streams, so
// that a big tree's expansion is not held again as a document and as its text.
void writeExpandedDocument(const Build& build, std::ostream& out);

// Shortest text that reads back as the same double ("0.1", "3", "-inf", "nan").
std::string formatNumber(double v);

} // namespace tp
