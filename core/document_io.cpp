#include "document_io.h"

#include "yaml_emitter.h"
#include "yaml_reader.h"

#include <algorithm>
#include <array>

namespace tp {
namespace {

constexpr std::array kCanonicalOrder = {"import", "memory", "common",    "root",  "variables", "set",
                                        "vars",   "ros",    "templates", "nodes", "samples"};

// A plain list of samples {variable: value}.
bool isSampleList(const Value& v) {
    return v.isList() &&
           std::all_of(v.items().begin(), v.items().end(), [](const Value& i) { return i.isMap(); });
}

void readMemory(Value::Entry& e, Document& doc, Diagnostics& diags) {
    const Value& v = e.value;
    if (!v.isScalar() || (v.text() != "javascript" && v.text() != "numeric"))
        diags.error(v.isNull() ? e.keyLoc : v.loc, "`memory` must be `javascript` or `numeric`");
    doc.memory = std::move(e.value); // kept as written, so that saving loses nothing
}

void readNodes(Value& v, Document& doc, Diagnostics& diags) {
    doc.hasNodes = true;
    if (v.isNull()) return;
    if (!v.isMap()) {
        diags.error(v.loc, "`nodes` must be a map from node names to their fields");
        return;
    }
    doc.nodes.reserve(doc.nodes.size() + v.entries().size());
    for (auto& e : v.entries()) {
        if (!e.value.isMap()) {
            diags.error(e.keyLoc, "node `" + e.key + "` must be a map of fields (type, children, ...)");
            continue;
        }
        doc.nodes.push_back({std::move(e.key), e.keyLoc, std::move(e.value)});
    }
    v = Value(); // the moved-from entries (a million for a flat sequence) are not needed any more
}

// The `# ...` comment block right above a template's name, without the `#`s: what the template does.
std::string leadingComment(const std::string& text, int line) {
    std::vector<std::string> lines;
    std::size_t pos = 0;
    while (pos <= text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string::npos) end = text.size();
        lines.push_back(text.substr(pos, end - pos));
        pos = end + 1;
    }
    std::string out;
    if (line >= 1 && line <= static_cast<int>(lines.size())) {
        // A trailing comment on the name's own line: `latch:   # remembers ...`
        const std::string& own = lines[line - 1];
        std::size_t h = own.find(" #");
        if (h != std::string::npos && own.find_first_not_of(' ') < h) {
            std::size_t c = own.find_first_not_of(' ', h + 2);
            if (c != std::string::npos) out = own.substr(c);
        }
    }
    if (!out.empty()) return out;
    for (int i = line - 2; i >= 0 && i < static_cast<int>(lines.size()); --i) {
        std::string l = lines[i];
        std::size_t h = l.find_first_not_of(' ');
        if (h == std::string::npos || l[h] != '#') break;
        l = l.substr(h + 1);
        if (!l.empty() && l[0] == ' ') l.erase(0, 1);
        out = l + (out.empty() ? "" : "\n") + out;
    }
    return out;
}

void readTemplates(const Value& v, const std::string& text, Document& doc, Diagnostics& diags) {
    if (v.isNull()) return;
    if (!v.isMap()) {
        diags.error(v.loc, "`templates` must be a map from template names to their definitions");
        return;
    }
    for (const auto& e : v.entries()) {
        if (!e.value.isMap()) {
            diags.error(e.keyLoc, "template `" + e.key + "` must be a map (args, nodes, children)");
            continue;
        }
        doc.templates.push_back({e.key, e.keyLoc, e.value, leadingComment(text, e.keyLoc.line), false});
    }
}

Value nodesToValue(const std::vector<NodeDecl>& nodes) {
    Value m = Value::map();
    for (const auto& n : nodes) m.entries().push_back({n.name, n.loc, n.body});
    return m;
}

Value templatesToValue(const std::vector<TemplateDecl>& templates) {
    Value m = Value::map();
    for (const auto& t : templates) m.entries().push_back({t.name, t.loc, t.body});
    return m;
}

// The value of one known section, or nullptr when the document doesn't have it.
std::optional<Value> sectionValue(const Document& doc, std::string_view key) {
    auto present = [](const Value& v) -> std::optional<Value> {
        if (v.isNull()) return std::nullopt;
        return v;
    };
    if (key == "import") return present(doc.imports);
    if (key == "common") return present(doc.common);
    if (key == "root") return present(doc.root);
    if (key == "variables") return present(doc.variables);
    if (key == "set") return present(doc.set);
    if (key == "vars") return present(doc.vars);
    if (key == "ros") return present(doc.ros);
    if (key == "memory") return present(doc.memory);
    if (key == "samples") return present(doc.samples);
    if (key == "templates") {
        if (doc.templates.empty()) return std::nullopt;
        return templatesToValue(doc.templates);
    }
    if (key == "nodes") {
        if (!doc.hasNodes && doc.nodes.empty()) return std::nullopt;
        return nodesToValue(doc.nodes);
    }
    for (const auto& e : doc.extra)
        if (e.key == key) return e.value;
    return std::nullopt;
}

} // namespace

std::optional<Document> parseDocument(const std::string& text, const std::string& path, Diagnostics& diags) {
    std::optional<Value> top = readYaml(text, path, diags);
    if (!top) return std::nullopt;
    Document doc;
    doc.path = path;
    if (top->isNull()) {
        diags.error({internPath(path), 1, 1}, "the file is empty: a tree file needs a `nodes` section");
        return doc;
    }
    if (isSampleList(*top)) { // an input-samples file, such as ABTM-2's test/io/input.yaml
        doc.samples = std::move(*top);
        doc.sectionOrder.push_back("samples");
        return doc;
    }
    if (!top->isMap()) {
        diags.error(top->loc,
                    "the top level must be a map with sections such as `nodes`, `templates`, `vars` "
                    "(or, in an input file, a list of samples {variable: value})");
        return doc;
    }
    for (auto& e : top->entries()) {
        doc.sectionOrder.push_back(e.key);
        doc.sectionPlaces.push_back({e.key, e.keyLoc, e.value.loc});
        Value& v = e.value; // moved out below: the parsed tree is not needed afterwards
        if (e.key == "nodes")
            readNodes(v, doc, diags);
        else if (e.key == "templates")
            readTemplates(v, text, doc, diags);
        else if (e.key == "import")
            doc.imports = std::move(v);
        else if (e.key == "common")
            doc.common = std::move(v);
        else if (e.key == "root")
            doc.root = std::move(v);
        else if (e.key == "variables")
            doc.variables = std::move(v);
        else if (e.key == "set")
            doc.set = std::move(v);
        else if (e.key == "vars")
            doc.vars = std::move(v);
        else if (e.key == "samples")
            doc.samples = std::move(v);
        else if (e.key == "ros")
            doc.ros = std::move(v);
        else if (e.key == "memory")
            readMemory(e, doc, diags);
        else {
            diags.warning(e.keyLoc,
                          "unknown top-level section `" + e.key + "`: kept on save, otherwise ignored");
            doc.extra.push_back(e);
        }
    }
    return doc;
}

std::optional<Document> loadDocumentFile(const std::string& path, Diagnostics& diags) {
    std::optional<std::string> text = readTextFile(path, diags);
    if (!text) return std::nullopt;
    return parseDocument(*text, path, diags);
}

Value documentToValue(const Document& doc) {
    Value top = Value::map();
    auto add = [&](const std::string& key) {
        if (top.find(key)) return;
        std::optional<Value> v = sectionValue(doc, key);
        if (!v) return;
        SourceLoc keyLoc;
        for (const Document::SectionPlace& p : doc.sectionPlaces)
            if (p.key == key) {
                keyLoc = p.keyLoc;
                if (key == "nodes" || key == "templates") v->loc = p.valueLoc; // built from the decls
            }
        top.set(key, std::move(*v), keyLoc);
    };
    for (const auto& key : doc.sectionOrder) add(key);
    for (const char* key : kCanonicalOrder) add(key);
    for (const auto& e : doc.extra) add(e.key);
    return top;
}

std::string saveDocument(const Document& doc) {
    return emitYaml(documentToValue(doc));
}

std::optional<Value> loadSamplesFile(const std::string& path, Diagnostics& diags) {
    std::optional<std::string> text = readTextFile(path, diags);
    if (!text) return std::nullopt;
    std::optional<Value> top = readYaml(*text, path, diags);
    if (!top) return std::nullopt;
    if (top->isMap()) {
        if (const Value* s = top->find("samples")) return *s;
        diags.error(top->loc, "an input file needs a top-level `samples:` list");
        return std::nullopt;
    }
    if (top->isList() || top->isNull()) return top;
    diags.error(top->loc, "an input file is a list of samples, or a map with a `samples:` list");
    return std::nullopt;
}

} // namespace tp
