#include "build.h"

#include "document_io.h"
#include "expression_cache.h"
#include "yaml_emitter.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <mutex>
#include <ostream>
#include <set>
#include <utility>

namespace tp {

namespace {

void finish(Build& b, const BuildOptions& opt) {
    if (!b.document) return;
    if (!b.diags.hasErrors() && !b.document->hasNodes && b.document->templates.empty() &&
        b.document->samples.isNull())
        b.diags.error({internPath(b.document->path), 1, 1}, "no `nodes` section: nothing to run");
    b.library = buildLibrary(*b.document, b.diags);
    b.tree = opt.keepNodeDecls ? expandDocument(*b.document, b.library, b.diags, opt.expand)
                               : expandDocumentDroppingDecls(*b.document, b.library, b.diags, opt.expand);
    // The samples file is compiled as it is read; the tree's own samples do not run.
    if (!opt.samplesFile.empty()) b.tree.samples = Value();
    b.memory = chooseMemory(*b.document, b.library.memoryImport, b.tree, opt.memory);
    if (!opt.keepNodeDecls) std::vector<NodeDecl>().swap(b.document->nodes); // the tree shares their fields
    // A flat sequence of a million nodes frees a million names here, before the program is compiled.
    if (!opt.keepChildLists)
        for (TreeNode& n : b.tree.nodes)
            if (std::as_const(n.fields).find("children")) n.fields.remove("children");
    CompileOptions copt;
    copt.strict = opt.strict;
    copt.keepCode = opt.keepCode;
    copt.memory = b.memory.kind;
    copt.samplesFile = opt.samplesFile;
    if (copt.memory == MemoryKind::JavaScript)
        for (const ScriptRef& s : b.library.scripts)
            if (!s.path.empty()) copt.scripts.push_back({s.path, s.source});
    // Compiled even when expansion failed, so that every expression error shows at once; any error
    // leaves the program not runnable.
    const bool expandErrors = b.diags.hasErrors();
    std::unique_lock<std::mutex> held;
    if (opt.expressionCache) {
        held = std::unique_lock(opt.expressionCache->inUse(), std::try_to_lock);
        if (held.owns_lock()) copt.cache = opt.expressionCache;
    }
    b.program = compileProgram(b.tree, b.diags, copt);
    if (copt.cache) copt.cache->endBuild();
    if (expandErrors) b.program.root = -1;
    if (b.tree.root < 0 && !b.diags.hasErrors() && b.document->hasNodes)
        b.diags.error({internPath(b.document->path), 1, 1}, "the tree has no nodes");
}

} // namespace

std::unique_ptr<Build> buildFromFile(const std::string& path, const BuildOptions& opt) {
    ProgressScope scope(opt.progress);
    auto b = std::make_unique<Build>();
    b->document = loadDocumentFile(path, b->diags);
    finish(*b, opt);
    return b;
}

std::unique_ptr<Build> buildFromText(const std::string& text, const std::string& path,
                                     const BuildOptions& opt) {
    ProgressScope scope(opt.progress);
    if (opt.progress) opt.progress->totalBytes = text.size();
    auto b = std::make_unique<Build>();
    b->document = parseDocument(text, path, b->diags);
    finish(*b, opt);
    return b;
}

std::unique_ptr<Build> buildFromDocument(Document doc, const BuildOptions& opt) {
    auto b = std::make_unique<Build>();
    b->document = std::move(doc);
    finish(*b, opt);
    return b;
}

namespace {

// The expanded document without its nodes (expandedNodeBody writes each): sections, variables, samples.
Document expandedSections(const Build& build) {
    Document out;
    if (build.document) { // all but its nodes and templates, which the expansion replaces
        const Document& d = *build.document;
        out.path = d.path;
        out.imports = d.imports;
        out.common = d.common;
        out.root = d.root;
        out.variables = d.variables;
        out.set = d.set;
        out.vars = d.vars;
        out.ros = d.ros;
        out.memory = d.memory;
        out.samples = d.samples;
        out.extra = d.extra;
        out.sectionOrder = d.sectionOrder;
        out.sectionPlaces = d.sectionPlaces;
        out.hasNodes = d.hasNodes;
    }
    // Only the JavaScript memory's part of `import` stays (its scripts); the memory is written explicitly,
    // so the expansion runs on the memory the original ran on.
    Value memoryImport;
    if (const Value* m = out.imports.isMap() ? out.imports.find("memory") : nullptr; m && m->isMap()) {
        memoryImport = *m;
        memoryImport.remove("yaml");
    }
    out.imports = Value();
    if (!memoryImport.isNull()) {
        out.imports = Value::map();
        out.imports.set("memory", memoryImport);
    }
    // Written whenever the expansion could read otherwise: on JavaScript, or with an `import.memory` kept.
    if (build.memory.kind == MemoryKind::JavaScript || !memoryImport.isNull()) {
        out.memory = Value::scalar(build.memory.kind == MemoryKind::JavaScript ? "javascript" : "numeric");
        if (std::find(out.sectionOrder.begin(), out.sectionOrder.end(), "memory") == out.sectionOrder.end())
            out.sectionOrder.insert(out.sectionOrder.begin(), "memory");
    }
    out.hasNodes = true;
    // Variables the document did not declare itself (imports, template `vars`) join `vars`.
    std::set<std::string> own;
    if (build.document) {
        Diagnostics ignored;
        for (const auto& v : declaredVariables(*build.document, ignored)) own.insert(v.name);
    }
    for (const auto& v : build.tree.variables) {
        if (own.count(v.name)) continue;
        if (out.vars.isNull()) out.vars = Value::map();
        if (!out.vars.find(v.name)) out.vars.set(v.name, Value::scalar(v.initial.empty() ? "0" : v.initial));
    }
    out.samples = build.tree.samples;
    std::erase(out.sectionOrder, "templates");
    if (out.imports.isNull()) std::erase(out.sectionOrder, "import");
    return out;
}

// A primary node's fields with its type spelled as the expansion resolved it. The fields are shared (not
// copied, unless they lent references) when they spell it so already: a template's members and the file's
// own nodes, mostly.
Value expandedNodeBody(const TreeNode& n) {
    const std::string_view type = nodeTypeName(n.type);
    const Value* written = std::as_const(n.fields).find("type");
    if (written && written->isScalar() && written->text() == type) return n.fields;
    Value body = n.fields;
    body.set("type", Value::scalar(std::string(type)));
    body.forgetReferences(); // none is kept: the writer's copies share its items
    return body;
}

} // namespace

Document expandedDocument(const Build& build) {
    Document out = expandedSections(build);
    out.nodes.reserve(build.tree.nodes.size());
    for (const auto& n : build.tree.nodes) out.nodes.push_back({n.name, n.loc, expandedNodeBody(n)});
    return out;
}

void writeExpandedDocument(const Build& build, std::ostream& out) {
    // The sections as saveDocument writes them, in its order; `nodes` is written a node at a time from the
    // tree, so the expansion is never held a second time as a document or as one string.
    const Value top = documentToValue(expandedSections(build));
    if (!top.isMap() || top.entries().empty()) {
        out << emitYaml(top);
        return;
    }
    const auto& sections = top.entries();
    for (std::size_t i = 0; i < sections.size(); ++i) {
        if (i > 0) out << '\n';
        const Value::Entry& e = sections[i];
        if (e.key != "nodes" || build.tree.nodes.empty()) {
            out << emitEntry(e.key, e.value, 0);
            continue;
        }
        out << "nodes:\n";
        for (const TreeNode& n : build.tree.nodes) out << emitEntry(n.name, expandedNodeBody(n), 2);
    }
}

std::string formatNumber(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

} // namespace tp
