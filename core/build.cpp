#include "build.h"

#include "document_io.h"

#include <charconv>
#include <cmath>
#include <set>

namespace tp {

namespace {

void finish(Build& b, const BuildOptions& opt) {
    if (!b.document) return;
    if (!b.diags.hasErrors() && !b.document->hasNodes && b.document->templates.empty() &&
        b.document->samples.isNull())
        b.diags.error({internPath(b.document->path), 1, 1}, "no `nodes` section: nothing to run");
    b.library = buildLibrary(*b.document, b.diags);
    b.tree = expandDocument(*b.document, b.library, b.diags, opt.expand);
    if (!opt.samplesFile.empty()) {
        if (std::optional<Value> s = loadSamplesFile(opt.samplesFile, b.diags)) b.tree.samples = *s;
    }
    // Compiled even when expansion failed, so that every expression error shows at once; any error
    // leaves the program not runnable.
    const bool expandErrors = b.diags.hasErrors();
    b.program = compileProgram(b.tree, b.diags, {opt.strict});
    if (expandErrors) b.program.root = -1;
    if (b.tree.root < 0 && !b.diags.hasErrors() && b.document->hasNodes)
        b.diags.error({internPath(b.document->path), 1, 1}, "the tree has no nodes");
}

} // namespace

std::unique_ptr<Build> buildFromFile(const std::string& path, const BuildOptions& opt) {
    auto b = std::make_unique<Build>();
    b->document = loadDocumentFile(path, b->diags);
    finish(*b, opt);
    return b;
}

std::unique_ptr<Build> buildFromText(const std::string& text, const std::string& path,
                                     const BuildOptions& opt) {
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

Document expandedDocument(const Build& build) {
    Document out;
    if (build.document) {
        out = *build.document;
    }
    out.templates.clear();
    out.imports = Value();
    out.nodes.clear();
    out.hasNodes = true;
    for (const auto& n : build.tree.nodes) {
        Value body = n.fields;
        body.set("type", Value::scalar(std::string(nodeTypeName(n.type))));
        out.nodes.push_back({n.name, n.loc, body});
    }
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
    std::erase(out.sectionOrder, "import");
    return out;
}

std::string formatNumber(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

} // namespace tp
