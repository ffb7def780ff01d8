#include "template_library.h"

#include "builtin_templates.h"
#include "document_io.h"

#include <filesystem>
#include <set>

namespace fs = std::filesystem;

namespace tp {

void TemplateLibrary::add(TemplateDecl t, std::string origin) {
    auto it = index_.find(t.name);
    if (it != index_.end()) {
        store_[it->second] = std::move(t);
        origins_[it->second] = std::move(origin);
        return;
    }
    index_.emplace(t.name, store_.size());
    order_.push_back(t.name);
    store_.push_back(std::move(t));
    origins_.push_back(std::move(origin));
}

const TemplateDecl* TemplateLibrary::find(std::string_view name) const {
    auto it = index_.find(std::string(name));
    return it == index_.end() ? nullptr : &store_[it->second];
}

const std::string& TemplateLibrary::originOf(std::string_view name) const {
    static const std::string none;
    auto it = index_.find(std::string(name));
    return it == index_.end() ? none : origins_[it->second];
}

std::vector<const TemplateDecl*> TemplateLibrary::all() const {
    std::vector<const TemplateDecl*> out;
    for (const auto& n : order_) out.push_back(find(n));
    return out;
}

const TemplateLibrary& builtinTemplates() {
    static const TemplateLibrary lib = [] {
        TemplateLibrary l;
        for (const BuiltinFile& f : builtinTemplateFiles()) {
            Diagnostics d;
            std::string name = std::string("<built-in>/") + f.name;
            std::optional<Document> doc = parseDocument(f.text, name, d);
            if (!doc) continue;
            for (auto& t : doc->templates) {
                t.builtin = true;
                l.add(t, name);
            }
        }
        return l;
    }();
    return lib;
}

namespace {

struct ImportContext {
    Library& lib;
    Diagnostics& diags;
    std::vector<std::string> stack; // files being imported (cycle detection)
    std::set<std::string> done;
};

std::vector<Value> importEntries(const Document& doc, Diagnostics& diags) {
    std::vector<Value> out;
    const Value& imp = doc.imports;
    if (imp.isNull()) return out;
    if (imp.isScalar()) return {imp};
    if (imp.isList()) return imp.items();
    if (imp.isMap()) {
        for (const auto& e : imp.entries()) {
            if (e.key == "yaml") {
                if (e.value.isList())
                    out.insert(out.end(), e.value.items().begin(), e.value.items().end());
                else if (e.value.isScalar())
                    out.push_back(e.value);
            } else if (e.key == "memory") {
                diags.warning(e.keyLoc,
                              "`import.memory` (JavaScript scripts) is not supported and is ignored");
            } else {
                diags.warning(e.keyLoc, "unknown import kind `" + e.key + "` is ignored");
            }
        }
        return out;
    }
    return out;
}

void importInto(const Document& doc, ImportContext& ctx);

void importFile(const std::string& path, const SourceLoc& where, ImportContext& ctx) {
    for (const auto& s : ctx.stack)
        if (s == path) {
            std::string chain;
            for (const auto& f : ctx.stack) chain += fs::path(f).filename().string() + " -> ";
            ctx.diags.error(where, "import cycle: " + chain + fs::path(path).filename().string());
            return;
        }
    if (ctx.done.count(path)) return;
    Diagnostics local;
    std::optional<Document> doc = loadDocumentFile(path, local);
    for (auto d : local.all()) {
        if (!d.loc.known() && d.loc.file && *d.loc.file == path) {
            d.loc = where;
            d.message = "cannot import `" + path + "`: " + d.message;
        }
        ctx.diags.add(d);
    }
    if (!doc) return;
    ctx.done.insert(path);
    ctx.stack.push_back(path);
    importInto(*doc, ctx);
    ctx.stack.pop_back();
    for (const auto& t : doc->templates) ctx.lib.templates.add(t, path);
    Diagnostics varDiags;
    for (auto& v : declaredVariables(*doc, varDiags)) ctx.lib.importedVariables.push_back(v);
    ctx.diags.append(varDiags);
    ctx.lib.importedFiles.push_back(path);
}

void importInto(const Document& doc, ImportContext& ctx) {
    fs::path base = fs::path(doc.path).parent_path();
    for (const Value& entry : importEntries(doc, ctx.diags)) {
        if (!entry.isScalar()) {
            ctx.diags.error(entry.loc, "an import is a file path");
            continue;
        }
        if (entry.text() == "this") continue; // ABTM-2: the importing file itself
        fs::path p = fs::path(entry.text());
        if (p.is_relative()) p = base / p;
        std::error_code ec;
        fs::path canon = fs::weakly_canonical(p, ec);
        importFile(ec ? p.string() : canon.string(), entry.loc, ctx);
    }
}

} // namespace

Library buildLibrary(const Document& doc, Diagnostics& diags) {
    Library lib;
    lib.templates = builtinTemplates();
    ImportContext ctx{lib, diags, {}, {}};
    std::error_code ec;
    fs::path self = fs::weakly_canonical(fs::path(doc.path), ec);
    ctx.stack.push_back(ec ? doc.path : self.string());
    importInto(doc, ctx);
    for (const auto& t : doc.templates) {
        const TemplateDecl* previous = lib.templates.find(t.name);
        if (previous && !previous->builtin)
            diags.warning(t.loc, "template `" + t.name + "` overrides the one imported from " +
                                     lib.templates.originOf(t.name));
        lib.templates.add(t, doc.path);
    }
    return lib;
}

namespace {

void addScalarVars(const Value& v, const std::string& scope, std::vector<VariableDecl>& out,
                   Diagnostics& diags) {
    if (v.isScalar()) {
        out.push_back({v.text(), "", v.loc, scope});
        return;
    }
    if (!v.isList()) {
        if (!v.isNull()) diags.error(v.loc, "expected a list of variable names");
        return;
    }
    for (const auto& item : v.items()) {
        if (item.isScalar())
            out.push_back({item.text(), "", item.loc, scope});
        else
            diags.error(item.loc, "a variable name must be plain text");
    }
}

void addValueVars(const Value& v, const char* section, std::vector<VariableDecl>& out, Diagnostics& diags) {
    if (v.isNull()) return;
    if (!v.isMap()) {
        diags.error(v.loc, std::string("`") + section + "` must be a map {variable: initial value}");
        return;
    }
    for (const auto& e : v.entries()) {
        if (e.value.isMap() || e.value.isList()) {
            diags.error(e.value.loc, "the initial value of `" + e.key + "` must be a number");
            continue;
        }
        out.push_back({e.key, e.value.text(), e.keyLoc, ""});
    }
}

} // namespace

std::vector<VariableDecl> declaredVariables(const Document& doc, Diagnostics& diags) {
    std::vector<VariableDecl> out;
    if (doc.variables.isMap()) {
        for (const auto& e : doc.variables.entries()) addScalarVars(e.value, e.key, out, diags);
    } else if (!doc.variables.isNull()) {
        diags.error(doc.variables.loc,
                    "`variables` must be a map of scopes, e.g. {input: [a, b], output: [c]}");
    }
    addValueVars(doc.set, "set", out, diags);
    addValueVars(doc.vars, "vars", out, diags);
    return out;
}

} // namespace tp
