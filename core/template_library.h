// The templates a document can use: the built-in library, then imported files, then its own, later
// ones taking precedence. Also resolves `import:` (recursively, with cycle detection).
#pragma once

#include "diagnostics.h"
#include "document.h"
#include "tree.h"

#include <deque>
#include <string>
#include <unordered_map>
#include <vector>

namespace tp {

class TemplateLibrary {
  public:
    // Adds or overrides; `origin` names where it came from, for messages.
    void add(TemplateDecl t, std::string origin);
    const TemplateDecl* find(std::string_view name) const;
    const std::string& originOf(std::string_view name) const;
    // Every template, in the order first added (an override keeps its place).
    std::vector<const TemplateDecl*> all() const;
    bool empty() const { return index_.empty(); }

  private:
    std::deque<TemplateDecl> store_;
    std::deque<std::string> origins_;
    std::unordered_map<std::string, std::size_t> index_;
    std::vector<std::string> order_;
};

// The built-in template library (resources/templates), parsed once.
const TemplateLibrary& builtinTemplates();

// A JavaScript file listed in ABTM-2's `import: {memory: {scripts: [...]}}`, for the JavaScript memory.
struct ScriptRef {
    std::string written; // as written in import.memory.scripts
    std::string path;    // resolved absolute path; empty when not found
    std::string source;  // file contents ("" when not found)
    SourceLoc loc;       // where it was written
};

// What a document can see: built-ins, imports, its own templates; and the variables its imports declare.
struct Library {
    TemplateLibrary templates;
    std::vector<VariableDecl> importedVariables;
    std::vector<std::string> importedFiles; // absolute paths, in load order
    std::vector<ScriptRef> scripts; // import.memory.scripts of the document and of its imports, in load
                                    // order (the document's first), each path once
    SourceLoc memoryImport;         // the first `import.memory` seen (document first, then imports);
                                    // !known() if none
};

// Builds the library of `doc`: loads its imports and scripts and reports missing files, import cycles,
// and own templates that override imported ones (a warning). A relative path is looked for beside the
// importing file, then from each folder above it in turn (a warning says which path was used).
Library buildLibrary(const Document& doc, Diagnostics& diags);

// The variables a document declares itself (`vars`, `variables`, `set`, then the `ros:` topics' variables:
// subscribers' are inputs, publishers' outputs), in order, with their scopes.
std::vector<VariableDecl> declaredVariables(const Document& doc, Diagnostics& diags);

} // namespace tp
