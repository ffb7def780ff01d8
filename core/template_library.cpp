#include "template_library.h"

#include "builtin_templates.h"
#include "document_io.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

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
    // The scripts taken, by resolved path (a missing one: by the first place tried).
    std::set<std::string> scripts;
};

// What an `import:` lists: `[a.yaml]`, `a.yaml`, or ABTM-2's {yaml: [...], memory: {scripts: [...],
// reload: yes, yaml: [...]}} (guide.yaml writes `yaml` under `memory`).
struct ImportLists {
    std::vector<Value> yaml;
    std::vector<Value> scripts;
    SourceLoc memory; // the `memory` key
};

void appendPaths(const Value& v, std::vector<Value>& out) {
    if (v.isList())
        out.insert(out.end(), v.items().begin(), v.items().end());
    else if (!v.isNull())
        out.push_back(v);
}

void readMemoryImport(const Value::Entry& memory, ImportLists& out, Diagnostics& diags) {
    out.memory = memory.keyLoc;
    if (!memory.value.isMap()) {
        diags.warning(memory.value.loc,
                      "`import.memory` must be a map {scripts: [...], yaml: [...]}; it is ignored");
        return;
    }
    for (const auto& e : memory.value.entries()) {
        if (e.key == "scripts")
            appendPaths(e.value, out.scripts);
        else if (e.key == "yaml")
            appendPaths(e.value, out.yaml);
        else if (e.key != "reload") // ABTM-2: reload the memory on each rebuild; a tree here is always new
            diags.warning(e.keyLoc,
                          "unknown key `" + e.key + "` in `import.memory` (expected scripts, reload, yaml)");
    }
}

ImportLists importLists(const Document& doc, Diagnostics& diags) {
    ImportLists out;
    const Value& imp = doc.imports;
    if (!imp.isMap()) {
        appendPaths(imp, out.yaml);
        return out;
    }
    for (const auto& e : imp.entries()) {
        if (e.key == "yaml")
            appendPaths(e.value, out.yaml);
        else if (e.key == "memory")
            readMemoryImport(e, out, diags);
        else
            diags.warning(e.keyLoc, "unknown import kind `" + e.key + "` is ignored");
    }
    return out;
}

std::string canonicalPath(const fs::path& p) {
    std::error_code ec;
    fs::path c = fs::weakly_canonical(p, ec);
    return ec ? p.string() : c.string();
}

// Where a path written in `file` points. A relative one is looked for beside the file, then from each
// folder above it in turn: ABTM-2 resolved paths against the folder it was started from (often a build/
// folder below the project), so its files name their imports from there.
struct Resolved {
    std::string path;               // "" when not found
    std::string from;               // the folder above the file it was found from ("" if beside it)
    std::vector<std::string> tried; // every place looked at, beside the file first
};

Resolved resolvePath(const std::string& written, const std::string& file) {
    Resolved r;
    const fs::path p(written);
    std::error_code ec;
    auto found = [&](const fs::path& c) {
        const std::string place = c.lexically_normal().string();
        if (std::find(r.tried.begin(), r.tried.end(), place) != r.tried.end()) return false; // `/..` is `/`
        r.tried.push_back(place);
        return fs::is_regular_file(c, ec);
    };
    if (p.is_absolute()) {
        if (found(p)) r.path = canonicalPath(p);
        return r;
    }
    const fs::path dir = file.empty() ? fs::current_path(ec) : fs::absolute(fs::path(file), ec).parent_path();
    if (found(dir / p)) {
        r.path = canonicalPath(dir / p);
        return r;
    }
    if (file.empty()) return r; // an unsaved document: only the working folder
    for (fs::path up = dir; up.has_relative_path();) {
        up = up.parent_path();
        if (found(up / p)) {
            r.path = canonicalPath(up / p);
            r.from = canonicalPath(up);
            return r;
        }
    }
    return r;
}

void warnFoundAbove(const char* what, const Value& entry, const Resolved& r, Diagnostics& diags) {
    if (r.from.empty()) return;
    diags.warning(entry.loc, std::string(what) + " `" + entry.text() + "` is not beside this file; using `" +
                                 r.path + "` (found from the folder `" + r.from + "`)");
}

constexpr std::uintmax_t kMaxScriptBytes = 16u << 20;

// Reads a script into `s.source`; false (with an error) when it is too large or cannot be read.
bool readScript(ScriptRef& s, Diagnostics& diags) {
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(s.path, ec);
    if (!ec && size > kMaxScriptBytes) {
        diags.error(s.loc, "script `" + s.written + "` is larger than 16 MB (" + std::to_string(size) +
                               " bytes); it is not loaded");
        return false;
    }
    std::ifstream in(s.path, std::ios::binary);
    std::ostringstream text;
    if (!ec && in) text << in.rdbuf();
    if (ec || !in) {
        diags.error(s.loc, "cannot read script `" + s.path + "`; it is not loaded");
        return false;
    }
    s.source = std::move(text).str();
    return true;
}

void addScript(const Value& entry, const std::string& file, ImportContext& ctx) {
    if (!entry.isScalar()) {
        ctx.diags.error(entry.loc, "a script is a file path");
        return;
    }
    const Resolved r = resolvePath(entry.text(), file);
    const std::string key = r.path.empty() ? r.tried.front() : r.path;
    if (!ctx.scripts.insert(key).second) return;
    ScriptRef s{entry.text(), r.path, {}, entry.loc};
    if (r.path.empty()) {
        std::string tried;
        for (const auto& t : r.tried) tried += (tried.empty() ? "" : ", ") + t;
        ctx.diags.warning(entry.loc,
                          "script `" + entry.text() + "` not found (tried " + tried + "); it is not loaded");
    } else {
        warnFoundAbove("script", entry, r, ctx.diags);
        if (!readScript(s, ctx.diags)) return;
    }
    ctx.lib.scripts.push_back(std::move(s));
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

// The file's scripts first (ABTM-2 loads them before any yaml), then its yaml imports, depth first.
void importInto(const Document& doc, ImportContext& ctx) {
    const ImportLists lists = importLists(doc, ctx.diags);
    if (lists.memory.known() && !ctx.lib.memoryImport.known()) ctx.lib.memoryImport = lists.memory;
    for (const Value& script : lists.scripts) addScript(script, doc.path, ctx);
    for (const Value& entry : lists.yaml) {
        if (!entry.isScalar()) {
            ctx.diags.error(entry.loc, "an import is a file path");
            continue;
        }
        if (entry.text() == "this") continue; // ABTM-2: the importing file itself
        const Resolved r = resolvePath(entry.text(), doc.path);
        warnFoundAbove("import", entry, r, ctx.diags);
        if (!r.path.empty()) {
            importFile(r.path, entry.loc, ctx);
            continue;
        }
        const std::string beside = canonicalPath(r.tried.front());
        std::error_code ec;
        if (r.tried.size() > 1 && !fs::exists(beside, ec))
            ctx.diags.error(entry.loc, "cannot import `" + entry.text() + "`: not found beside this file (`" +
                                           beside + "`) nor from any folder above it");
        else
            importFile(beside, entry.loc, ctx); // says why it cannot be read (a folder, no permission)
    }
}

} // namespace

Library buildLibrary(const Document& doc, Diagnostics& diags) {
    Library lib;
    lib.templates = builtinTemplates();
    ImportContext ctx{lib, diags, {}, {}, {}};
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

// A variable that a `ros:` entry connects: declared with `scope` unless it is already (then it only gets
// the scope if it had none). Undeclared otherwise, it starts at 0.
void addRosVar(const Value& var, const char* scope, std::vector<VariableDecl>& out, Diagnostics& diags) {
    if (!var.isScalar() || var.text().empty()) {
        diags.warning(var.loc, "a `ros:` variable is a name");
        return;
    }
    for (auto& v : out)
        if (v.name == var.text()) {
            if (v.scope.empty()) v.scope = scope;
            return;
        }
    out.push_back({var.text(), "", var.loc, scope});
}

// ABTM-2's `ros:` section: {/topic: {type: subscriber|sub|publisher|pub, var: NAME, msg: pkg/Msg}} and action
// clients {NAME: {type: simple_action_client|sac, goal: VAR, feedback: VAR, ...}}. What a subscriber or an
// action server writes is an input; what the tree sends, an output.
void addRosVars(const Value& ros, std::vector<VariableDecl>& out, Diagnostics& diags) {
    if (ros.isNull()) return;
    if (!ros.isMap()) {
        diags.warning(ros.loc, "`ros` must be a map {/topic: {type: subscriber, var: NAME, msg: pkg/Msg}}");
        return;
    }
    static constexpr std::pair<const char*, const char*> kActionVars[] = {
        {"goal", "output"},    {"cancel", "output"}, {"goal_id", "output"},
        {"feedback", "input"}, {"result", "input"},  {"status", "input"}};
    for (const auto& e : ros.entries()) {
        const Value* type = e.value.find("type");
        const std::string t = type && type->isScalar() ? type->text() : std::string();
        const bool sub = t == "subscriber" || t == "sub", pub = t == "publisher" || t == "pub";
        if (sub || pub) {
            if (const Value* var = e.value.find("var"))
                addRosVar(*var, sub ? "input" : "output", out, diags);
            else
                diags.warning(e.keyLoc, "ros topic `" + e.key + "` has no `var`");
        } else if (t == "simple_action_client" || t == "sac") {
            for (const auto& [field, scope] : kActionVars)
                if (const Value* var = e.value.find(field)) addRosVar(*var, scope, out, diags);
        } else {
            diags.warning(type ? type->loc : e.keyLoc,
                          "ros entry `" + e.key + "` has " +
                              (t.empty() ? "no type" : "the unknown type `" + t + "`") +
                              " (expected subscriber, sub, publisher, pub, simple_action_client or sac)");
        }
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
    addRosVars(doc.ros, out, diags);
    return out;
}

} // namespace tp
