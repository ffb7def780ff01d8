#include "expander.h"

#include "build_progress.h"
#include "expansion_cache.h"
#include "input_limits.h"
#include "substitution.h"

#include <algorithm>
#include <mutex>
#include <set>
#include <span>
#include <unordered_map>
#include <unordered_set>
#include <utility>

namespace tp {

bool isViewField(std::string_view key) {
    return key == "type" || key == "hide" || key == "color" || key == "class" || key == "view" ||
           key == "parent";
}

namespace {

// Argument names a template may not declare: they are fields of every node. `parent` may be one (it is
// then also the instance's `parent` field): ABTM-2's templates forward it, `parent: $parent`.
bool isReservedArgName(std::string_view n) {
    return n == "type" || n == "hide" || n == "color" || n == "class" || n == "name";
}

bool isIdentifier(std::string_view s) {
    if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
    return std::all_of(s.begin(), s.end(),
                       [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

struct ArgSpec {
    std::vector<std::pair<std::string, SourceLoc>> required;
    std::vector<Value::Entry> optional; // name -> default
    std::vector<Value::Entry> construct;
    std::vector<std::string> viewExclude; // arguments the hidden view leaves out
    bool has(const std::string& n) const {
        for (const auto& r : required)
            if (r.first == n) return true;
        for (const auto& o : optional)
            if (o.key == n) return true;
        for (const auto& c : construct)
            if (c.key == n) return true;
        return false;
    }
    std::string list() const {
        std::string out;
        for (const auto& r : required) out += (out.empty() ? "" : ", ") + r.first;
        for (const auto& o : optional) out += (out.empty() ? "" : ", ") + o.key;
        return out.empty() ? "no arguments" : out;
    }
};

// What the hidden view shows of an instance (SPEC §9): the `view:` map of its `$name` node (`generated`,
// substituted), else its arguments without `view_exclude` and without the fields every node has (`parent`
// even when it is an argument: the edge to the parent shows it).
Value viewArguments(const Value& args, const ArgSpec& spec, const std::vector<Value::Entry>& generated,
                    const std::string& name) {
    for (const auto& e : generated)
        if (e.key == name)
            if (const Value* view = e.value.find("view"); view && view->isMap()) return *view;
    const auto& ex = spec.viewExclude;
    const auto shown = [&](const Value::Entry& e) {
        const bool nodeField = isViewField(e.key) && (e.key == "parent" || !spec.has(e.key));
        return !nodeField && std::find(ex.begin(), ex.end(), e.key) == ex.end();
    };
    // Usually every argument shows: the view shares the arguments' items instead of copying them (a
    // hundred thousand instances hold no second map each).
    const auto& entries = args.entries();
    if (std::all_of(entries.begin(), entries.end(), shown)) return args;
    Value out = Value::map(args.loc);
    for (const auto& e : entries)
        if (shown(e)) out.entries().push_back(e);
    return out;
}

class Expander {
  public:
    Expander(const Library& lib, Diagnostics& diags, const ExpandOptions& opt)
        : lib_(lib), diags_(diags), opt_(opt) {}

    // `dropFrom`: the same document, whose templated declarations' fields are dropped once expanded.
    Tree run(const Document& doc, Document* dropFrom = nullptr);
    bool expandOnce(const std::string& name, const SourceLoc& loc, const Value& body, const TemplateDecl& t,
                    InstanceExpansion& out);

  private:
    void addNode(const std::string& name, const SourceLoc& loc, const Value& body, int instance, int depth);
    void instantiate(const std::string& name, const SourceLoc& loc, const Value& body, int parentInstance,
                     int depth);
    bool readArgSpec(const TemplateDecl& t, ArgSpec& spec, bool report);
    bool bindArguments(const TemplateDecl& t, const ArgSpec& spec, const std::string& name,
                       const SourceLoc& loc, const Value& body, Substitution& sub);
    void collectVars(const Value& vars, const Substitution& sub, std::vector<Value::Entry>& out);
    bool generate(const TemplateDecl& t, const std::string& name, const Value& body, const ArgSpec& spec,
                  const Substitution& sub, InstanceExpansion& out);
    void checkUnusedTemplate(const TemplateDecl& t);
    std::string describe(int instance) const;
    void link(const Document& doc);
    // `byParent`: the first declaration whose `parent` says it is the root, or null.
    void chooseRoot(const Document& doc, const NodeDecl* byParent);
    void checkCycles();
    // `name` could not be built: its children lists skip it (no cascade of errors) and the GUI draws it
    // marked with the last error, which is the one that said why.
    void fail(const std::string& name) {
        failed_.insert(name);
        if (!diags_.empty()) failedWhy_[name] = diags_.all().back().message;
    }
    // Where the file declares `node`: a templated node's `$name` node at the templated node's own line (its
    // own loc is inside the template), every other node at its name.
    const SourceLoc& declaredAt(int node) const;

    const Library& lib_;
    Diagnostics& diags_;
    ExpandOptions opt_;
    Tree tree_;
    std::vector<std::vector<Value>> pendingViewChildren_;    // per instance, names before resolution
    std::unordered_set<std::string> failed_;                 // nodes that could not be built (no cascades)
    std::unordered_map<std::string, std::string> failedWhy_; // ... and the error that said why
    std::unordered_set<std::string> duplicated_;             // names made twice (the first one is kept)
    std::set<int> inCycle_; // nodes of a reported cycle (not root candidates)
    std::set<std::string> usedTemplates_;
    // Each template's argument spec, read once it was read without a problem (a spec with one is read, and
    // reported, at every instance as before).
    std::unordered_map<const TemplateDecl*, ArgSpec> specs_;
    // Set by the first error that says the expansion runs away (too many nodes, too much text, too deep):
    // nothing more is expanded, so there is one message rather than one per branch of a growing tree.
    bool tooLarge_ = false;
    std::uint64_t producedBytes_ = 0; // text of the node collections substituted so far
    int outermost(int instance) const;
    void stop(const SourceLoc& loc, const std::string& message);
};

// The instance the user wrote that `instance` is part of (-1 for the file's own nodes).
int Expander::outermost(int instance) const {
    while (instance >= 0 && tree_.instances[instance].parentInstance >= 0)
        instance = tree_.instances[instance].parentInstance;
    return instance;
}

void Expander::stop(const SourceLoc& loc, const std::string& message) {
    diags_.error(loc, message);
    tooLarge_ = true;
}

// Bytes of the keys and texts of generated entries: what a substitution produced.
std::uint64_t textBytes(const Value& v) {
    std::uint64_t n = v.text().size();
    for (const Value& item : v.items()) n += textBytes(item);
    for (const Value::Entry& e : v.entries()) n += e.key.size() + textBytes(e.value);
    return n;
}

std::string Expander::describe(int instance) const {
    if (instance < 0) return "the file";
    const auto& in = tree_.instances[instance];
    return "instance `" + in.name + "` of template `" + in.templateName + "`";
}

void Expander::addNode(const std::string& name, const SourceLoc& loc, const Value& body, int instance,
                       int depth) {
    if (tooLarge_) return;
    const Value* typeV = body.find("type");
    if (!typeV || !typeV->isScalar() || typeV->text().empty()) {
        diags_.error(loc, "node `" + name +
                              "` has no `type` (sequence, selector, skipper, parallel, action, "
                              "condition, or t/TEMPLATE)");
        fail(name);
        return;
    }
    const std::string& type = typeV->text();
    if (type.rfind("t/", 0) == 0 || type.rfind("template/", 0) == 0) {
        instantiate(name, loc, body, instance, depth);
        return;
    }
    std::optional<NodeType> t = parseNodeType(type);
    if (!t) {
        diags_.error(typeV->loc, "unknown node type `" + type + "` for node `" + name +
                                     "` (expected sequence, selector, skipper, parallel, action, condition, "
                                     "or t/TEMPLATE)");
        fail(name);
        return;
    }
    if (const int found = tree_.find(name); found >= 0) {
        const TreeNode& other = tree_.nodes[found];
        std::string where =
            other.loc.known() ? " at " + other.loc.fileName() + ":" + std::to_string(other.loc.line) : "";
        diags_.error(loc, "duplicate node name `" + name + "`: made by " + describe(instance) +
                              " and already by " + describe(other.instance) + where);
        duplicated_.insert(name);
        return;
    }
    if ((tree_.nodes.size() & 4095) == 4095)
        if (const BuildProgress* p = currentProgress(); p && p->cancelled()) {
            stop(loc, kBuildCancelled);
            return;
        }
    if (tree_.nodes.size() >= opt_.maxNodes) {
        // Report it where the user wrote it: the outermost instance being expanded.
        const int outer = outermost(instance);
        stop(outer >= 0 ? tree_.instances[outer].loc : loc,
             "the expanded tree exceeds the limit of " + std::to_string(opt_.maxNodes) +
                 " nodes (while expanding " + describe(outer) + "; raise it with --max-nodes)");
        return;
    }
    TreeNode n;
    n.name = name;
    n.type = *t;
    n.loc = loc;
    n.fields = body;
    n.instance = instance;
    if (const Value* h = body.find("hide"); h && h->isScalar())
        n.hide = !(h->text() == "0" || h->text() == "false" || h->text() == "no" || h->text().empty());
    tree_.nodes.push_back(std::move(n));
    tree_.indexLastNode();
}

bool Expander::readArgSpec(const TemplateDecl& t, ArgSpec& spec, bool report) {
    bool ok = true;
    auto problem = [&](const SourceLoc& l, const std::string& m) {
        if (report)
            diags_.error(l, m);
        else
            diags_.warning(l, m + " (template `" + t.name + "` is not used)");
        ok = false;
    };
    // ABTM-2 writes `view_exclude` under `args` and at the template's top level alike.
    auto readViewExclude = [&](const Value& v) {
        if (v.isNull()) return;
        std::vector<Value> items = v.isList() ? v.items() : std::vector<Value>{v};
        for (const auto& item : items) {
            if (item.isScalar())
                spec.viewExclude.push_back(item.text());
            else
                problem(item.loc, "`view_exclude` is a list of argument names");
        }
    };
    if (const Value* ve = t.body.find("view_exclude")) readViewExclude(*ve);
    const Value* args = t.body.find("args");
    if (!args || args->isNull()) return ok;
    if (!args->isMap()) {
        problem(args->loc,
                "`args` of template `" + t.name + "` must be a map {required: [...], optional: {...}}");
        return false;
    }
    auto checkName = [&](const std::string& n, const SourceLoc& l) {
        if (isReservedArgName(n))
            problem(l, "`" + n + "` cannot be an argument name: it is a field of every node");
        else if (!isIdentifier(n))
            problem(l, "argument name `" + n + "` is not an identifier");
    };
    for (const auto& e : args->entries()) {
        if (e.key == "required") {
            std::vector<Value> items = e.value.isList() ? e.value.items() : std::vector<Value>{e.value};
            for (const auto& item : items) {
                if (!item.isScalar()) {
                    problem(item.loc, "a required argument is a name");
                    continue;
                }
                checkName(item.text(), item.loc);
                spec.required.emplace_back(item.text(), item.loc);
            }
        } else if (e.key == "optional") {
            if (!e.value.isMap()) {
                if (!e.value.isNull()) problem(e.value.loc, "`optional` must be a map {argument: default}");
                continue;
            }
            for (const auto& o : e.value.entries()) {
                checkName(o.key, o.keyLoc);
                spec.optional.push_back(o);
            }
        } else if (e.key == "construct") {
            if (!e.value.isMap()) {
                problem(e.value.loc,
                        "`construct` must be a map {new_argument: {from: list_argument, V: pattern}}");
                continue;
            }
            for (const auto& c : e.value.entries()) {
                checkName(c.key, c.keyLoc);
                spec.construct.push_back(c);
            }
        } else if (e.key == "view_exclude") {
            readViewExclude(e.value);
        } else {
            problem(e.keyLoc, "unknown key `" + e.key +
                                  "` in `args` (expected required, optional, construct, view_exclude)");
        }
    }
    return ok;
}

bool Expander::bindArguments(const TemplateDecl& t, const ArgSpec& spec, const std::string& name,
                             const SourceLoc& loc, const Value& body, Substitution& sub) {
    bool ok = true;
    std::set<std::string> given;
    for (const auto& e : body.entries()) {
        if (isViewField(e.key) && !spec.has(e.key)) continue;
        if (!spec.has(e.key)) {
            diags_.error(e.keyLoc, "unknown argument `" + e.key + "` for template `" + t.name +
                                       "` (it takes " + spec.list() + ")");
            ok = false;
            continue;
        }
        if (e.value.isMap() ||
            (e.value.isList() && std::any_of(e.value.items().begin(), e.value.items().end(),
                                             [](const Value& v) { return !v.isScalar(); }))) {
            diags_.error(e.value.loc, "argument `" + e.key + "` must be a text or a list of texts");
            ok = false;
            continue;
        }
        given.insert(e.key);
        sub.set(e.key, e.value);
    }
    for (const auto& [r, rloc] : spec.required)
        if (!given.count(r)) {
            diags_.error(loc, "instance `" + name + "` of template `" + t.name +
                                  "` misses the required argument `" + r + "`");
            ok = false;
        }
    // Defaults may refer to other arguments and to $name: resolve them to a fixed point.
    std::vector<const Value::Entry*> defaulted;
    for (const auto& o : spec.optional)
        if (!given.count(o.key)) {
            defaulted.push_back(&o);
            sub.set(o.key, o.value);
        }
    // Each round says what it found wrong; only the last round's messages are kept, as every round finds
    // the same (a default that puts a list into a text was reported once per round).
    bool settled = defaulted.empty();
    Diagnostics lastRound;
    for (std::size_t round = 0; round <= defaulted.size() + 1 && !settled; ++round) {
        settled = true;
        lastRound = Diagnostics();
        for (const Value::Entry* o : defaulted) {
            Value v = sub.value(o->value, lastRound);
            if (!(v == *sub.get(o->key))) {
                sub.set(o->key, v);
                settled = false;
            }
        }
    }
    diags_.append(lastRound);
    if (!settled) {
        diags_.error(loc, "the defaults of template `" + t.name + "` refer to each other without end");
        ok = false;
    }
    // construct: {new: {from: list, V: "pattern with $V and $K"}}
    for (const auto& c : spec.construct) {
        const Value* from = c.value.find("from");
        const Value* pattern = c.value.find("V");
        if (!from || !from->isScalar() || !pattern || !pattern->isScalar()) {
            diags_.error(c.keyLoc, "construct `" + c.key + "` needs `from: LIST_ARGUMENT` and `V: PATTERN`");
            ok = false;
            continue;
        }
        const Value* list = sub.get(from->text());
        if (!list || !list->isList()) {
            diags_.error(from->loc,
                         "construct `" + c.key + "`: `" + from->text() + "` is not a list argument");
            ok = false;
            continue;
        }
        Value built = Value::list(c.keyLoc);
        for (std::size_t k = 0; k < list->items().size(); ++k) {
            Substitution inner = sub;
            inner.set("V", list->items()[k]);
            inner.set("K", Value::scalar(std::to_string(k)));
            built.push(Value::scalar(inner.text(pattern->text(), pattern->loc, diags_), pattern->loc));
        }
        sub.set(c.key, built);
    }
    return ok;
}

void Expander::collectVars(const Value& vars, const Substitution& sub, std::vector<Value::Entry>& out) {
    if (vars.isNull()) return;
    if (!vars.isMap()) {
        diags_.error(vars.loc, "template `vars` must be a map {variable: initial value}");
        return;
    }
    Value v = sub.value(vars, diags_);
    out.insert(out.end(), v.entries().begin(), v.entries().end());
}

void Expander::instantiate(const std::string& name, const SourceLoc& loc, const Value& body,
                           int parentInstance, int depth) {
    if (tooLarge_) return;
    const Value* typeV = body.find("type");
    std::string tname = typeV->text().substr(typeV->text().find('/') + 1);
    const TemplateDecl* t = lib_.templates.find(tname);
    if (!t) {
        diags_.error(typeV->loc, "unknown template `" + tname + "` for node `" + name + "`");
        fail(name);
        return;
    }
    usedTemplates_.insert(tname);
    Value args = Value::map(body.loc);
    args.entries().reserve(body.entries().size() - 1);
    for (const auto& e : body.entries())
        if (e.key != "type") args.entries().push_back(e);
    args.forgetReferences(); // copies share its items: the hidden view's arguments usually are these
    // Same template with the same arguments further up: it would never end.
    for (int p = parentInstance; p >= 0; p = tree_.instances[p].parentInstance) {
        if (tree_.instances[p].templateName == tname && tree_.instances[p].args == args) {
            diags_.error(loc, "template recursion without end: `" + tname +
                                  "` instantiates itself with the same "
                                  "arguments (through " +
                                  describe(p) + ")");
            fail(name);
            return;
        }
    }
    if (depth >= opt_.maxDepth) {
        stop(loc, "templates nested deeper than " + std::to_string(opt_.maxDepth) +
                      " levels: recursion without end? (at " + describe(parentInstance) + ")");
        fail(name);
        return;
    }
    auto known = specs_.find(t);
    if (known == specs_.end()) {
        ArgSpec read;
        if (!readArgSpec(*t, read, true)) {
            fail(name);
            return;
        }
        known = specs_.emplace(t, std::move(read)).first;
    }
    const ArgSpec& spec = known->second;
    // The last build's expansion of this very template and these very fields, if it had nothing to say:
    // binding the arguments again would only give the same substitution, without a message either.
    ExpansionCache* cache = opt_.cache;
    const InstanceExpansion* kept = cache ? cache->find(name, t->body, body) : nullptr;
    const std::size_t messages = diags_.all().size();
    Substitution sub(kept ? std::string() : name);
    if (!kept && !bindArguments(*t, spec, name, loc, body, sub)) {
        fail(name);
        return;
    }
    int self = static_cast<int>(tree_.instances.size());
    TemplateInstance inst;
    inst.name = name;
    inst.templateName = tname;
    inst.loc = loc;
    inst.args = std::move(args);
    inst.parentInstance = parentInstance;
    tree_.instances.push_back(std::move(inst));
    pendingViewChildren_.emplace_back();
    if (!tree_.instanceByName.emplace(name, self).second) {
        // Reported as a duplicate node name when its $name node is added.
    }

    // A kept expansion is read where the cache holds it (its entries stay put while nested instances add
    // theirs).
    InstanceExpansion made;
    bool generated = true;
    if (!kept) {
        generated = generate(*t, name, body, spec, sub, made);
        for (const auto& e : made.nodes) made.textBytes += e.key.size() + textBytes(e.value);
        if (cache && generated && diags_.all().size() == messages) cache->store(name, t->body, body, made);
    }
    const InstanceExpansion& gen = kept ? *kept : made;
    // A template that grows its arguments (`n: $n$n`) doubles its text at every level: counted, so that
    // it stops long before memory runs out.
    producedBytes_ += gen.textBytes;
    if (producedBytes_ > opt_.maxExpansionBytes) {
        const int outer = outermost(self);
        stop(tree_.instances[outer].loc, "template expansion produces more than " +
                                             describeBytes(opt_.maxExpansionBytes) +
                                             " of text (while expanding " + describe(outer) +
                                             (outer == self ? std::string() : ", at " + describe(self)) +
                                             "; raise it with --max-expansion-text)");
        fail(name);
        return;
    }
    tree_.instances[self].viewArgs = viewArguments(tree_.instances[self].args, spec, gen.nodes, name);
    for (auto& v : gen.vars) tree_.variables.push_back({v.key, v.value.text(), v.keyLoc, ""});
    if (!generated) {
        fail(name);
        return;
    }
    if (gen.viewChildren.isList())
        pendingViewChildren_[self] = gen.viewChildren.items();
    else if (gen.viewChildren.isScalar())
        pendingViewChildren_[self] = {gen.viewChildren};
    for (const auto& e : gen.nodes) {
        if (!e.value.isMap()) {
            diags_.error(e.keyLoc,
                         "node `" + e.key + "` of template `" + tname + "` must be a map of fields");
            continue;
        }
        addNode(e.key, e.keyLoc, e.value, self, depth + 1);
    }
}

bool Expander::generate(const TemplateDecl& t, const std::string& name, const Value& body,
                        const ArgSpec& spec, const Substitution& sub, InstanceExpansion& out) {
    const std::string& tname = t.name;
    // The node collection: `nodes`, then every `unpack` section, each substituted.
    std::vector<Value::Entry>& generated = out.nodes;
    if (const Value* nodes = t.body.find("nodes"); nodes && nodes->isMap()) {
        generated = std::move(sub.value(*nodes, diags_).entries());
    } else {
        diags_.error(t.loc, "template `" + tname + "` has no `nodes` map");
        return false;
    }
    collectVars(t.body.find("vars") ? *t.body.find("vars") : Value(), sub, out.vars);
    if (const Value* unpack = t.body.find("unpack"); unpack && unpack->isMap()) {
        for (const auto& u : unpack->entries()) {
            const Value* list = sub.get(u.key);
            if (!list || !list->isList()) {
                diags_.error(u.keyLoc,
                             "unpack `" + u.key + "`: not a list argument of template `" + tname + "`");
                continue;
            }
            for (std::size_t k = 0; k < list->items().size(); ++k) {
                Substitution inner = sub;
                inner.set("V", list->items()[k]);
                inner.set("K", Value::scalar(std::to_string(k)));
                Value block = inner.value(u.value, diags_);
                if (const Value* n = block.find("nodes"); n && n->isMap())
                    generated.insert(generated.end(), n->entries().begin(), n->entries().end());
                if (const Value* vs = block.find("vars")) collectVars(*vs, Substitution(name), out.vars);
            }
        }
    }
    if (std::none_of(generated.begin(), generated.end(),
                     [&](const Value::Entry& e) { return e.key == name; })) {
        diags_.error(t.loc, "template `" + tname + "` has no `$name` node (the node its parent ticks)");
        return false;
    }
    if (const Value* vc = t.body.find("children")) out.viewChildren = sub.value(*vc, diags_);
    // The instance's own view fields (hide, color, ...) go to its $name node.
    for (auto& e : generated)
        if (e.key == name && e.value.isMap())
            for (const auto& f : body.entries())
                if (f.key != "type" && isViewField(f.key) && !spec.has(f.key))
                    e.value.set(f.key, f.value, f.keyLoc);
    for (auto& e : generated) e.value.forgetReferences(); // no reference into them is held
    return true;
}

bool Expander::expandOnce(const std::string& name, const SourceLoc& loc, const Value& body,
                          const TemplateDecl& t, InstanceExpansion& out) {
    ArgSpec spec;
    Substitution sub(name);
    return readArgSpec(t, spec, true) && bindArguments(t, spec, name, loc, body, sub) &&
           generate(t, name, body, spec, sub, out);
}

void Expander::checkUnusedTemplate(const TemplateDecl& t) {
    ArgSpec spec;
    readArgSpec(t, spec, false);
    const Value* nodes = t.body.find("nodes");
    if (!nodes || !nodes->isMap()) {
        diags_.warning(t.loc, "template `" + t.name + "` has no `nodes` map (it is not used)");
        return;
    }
    if (!nodes->find("$name"))
        diags_.warning(t.loc, "template `" + t.name + "` has no `$name` node (it is not used)");
    for (const auto& e : t.body.entries())
        if (e.key != "args" && e.key != "nodes" && e.key != "children" && e.key != "vars" &&
            e.key != "unpack" && e.key != "view_exclude" && e.key != "comment")
            diags_.warning(e.keyLoc, "unknown key `" + e.key + "` in template `" + t.name + "`");
}

void Expander::link(const Document& doc) {
    (void)doc;
    const int n = static_cast<int>(tree_.nodes.size());
    for (int i = 0; i < n; ++i) {
        TreeNode& node = tree_.nodes[i];
        // Read through const: a non-const find would unshare the fields from the document's.
        const Value* ch = std::as_const(node.fields).find("children");
        if (!isControl(node.type)) {
            if (ch && ch->isList() && !ch->items().empty())
                diags_.warning(ch->loc, "`" + node.name + "` is a " + std::string(nodeTypeName(node.type)) +
                                            ": its children are ignored");
            continue;
        }
        if (!ch || ch->isNull() || (ch->isList() && ch->items().empty())) {
            diags_.error(ch ? ch->loc : node.loc, "control node `" + node.name +
                                                      "` has no children (`children` is "
                                                      "missing or empty)");
            continue;
        }
        // The items in place (a copy would cost a Value a child: a million for a flat sequence).
        const std::span<const Value> items =
            ch->isList() ? std::span<const Value>(ch->items()) : std::span<const Value>(ch, 1);
        if (ch->isScalar())
            diags_.warning(ch->loc,
                           "`children` of `" + node.name + "` should be a list: [" + ch->text() + "]");
        for (const auto& item : items) {
            if (!item.isScalar()) {
                diags_.error(item.loc, "a child is a node name");
                continue;
            }
            int c = tree_.find(item.text());
            if (c < 0) {
                if (!failed_.count(item.text()) && !tooLarge_)
                    diags_.error(item.loc,
                                 "child `" + item.text() + "` of `" + node.name + "` does not exist");
                if (!tooLarge_) {
                    auto why = failedWhy_.find(item.text());
                    tree_.broken.push_back(
                        {static_cast<int>(i), static_cast<int>(node.children.size()), item.text(), item.loc,
                         why != failedWhy_.end() ? why->second : "`" + item.text() + "` is not declared"});
                }
                continue;
            }
            if (tree_.nodes[c].parent >= 0) {
                if (duplicated_.count(item.text())) continue; // already reported as a duplicate
                diags_.error(item.loc, "node `" + item.text() + "` has two parents: `" +
                                           tree_.nodes[tree_.nodes[c].parent].name + "` and `" + node.name +
                                           "`");
                continue;
            }
            if (c == i) {
                diags_.error(item.loc, "node `" + node.name + "` is its own child");
                continue;
            }
            tree_.nodes[c].parent = i;
            node.children.push_back(c);
        }
    }
    // Instances: root, members, view children, nesting.
    for (std::size_t k = 0; k < tree_.instances.size(); ++k) {
        TemplateInstance& in = tree_.instances[k];
        in.rootNode = tree_.find(in.name);
        if (in.parentInstance >= 0)
            tree_.instances[in.parentInstance].childInstances.push_back(static_cast<int>(k));
        for (const auto& vc : pendingViewChildren_[k]) {
            if (!vc.isScalar()) continue;
            int c = tree_.find(vc.text());
            if (c >= 0)
                in.viewChildren.push_back(c);
            else if (!failed_.count(vc.text()) && !tooLarge_)
                diags_.error(in.loc, "view child `" + vc.text() + "` of " + describe(static_cast<int>(k)) +
                                         " does not exist");
        }
    }
    for (int i = 0; i < n; ++i)
        for (int k = tree_.nodes[i].instance; k >= 0; k = tree_.instances[k].parentInstance)
            tree_.instances[k].members.push_back(i);
}

// `parent: ~` or `parent: ""`: the node is the root (ABTM-2).
bool saysItIsTheRoot(const NodeDecl& nd) {
    const Value* p = nd.body.find("parent");
    return p && (p->isNull() || (p->isScalar() && p->text().empty() && p->quoted));
}

void Expander::chooseRoot(const Document& doc, const NodeDecl* byParent) {
    auto pick = [&](const Value* v, const char* how) {
        if (!v || !v->isScalar()) return false;
        int r = tree_.find(v->text());
        if (r < 0) {
            if (!failed_.count(v->text()))
                diags_.error(v->loc,
                             std::string("the root `") + v->text() + "` (" + how + ") does not exist");
            return true;
        }
        tree_.root = r;
        return true;
    };
    if (doc.common.isMap() && pick(doc.common.find("root_child"), "common.root_child")) return;
    if (byParent) {
        Value name = Value::scalar(byParent->name, byParent->loc);
        pick(&name, "parent: \"\"");
        return;
    }
    if (pick(doc.root.isScalar() ? &doc.root : nullptr, "root:")) return;
    std::vector<int> orphans;
    for (int i = 0; i < static_cast<int>(tree_.nodes.size()); ++i)
        if (tree_.nodes[i].parent < 0 && !inCycle_.count(i)) orphans.push_back(i);
    if (orphans.size() == 1) {
        tree_.root = orphans[0];
        return;
    }
    if (orphans.empty()) {
        if (!tree_.nodes.empty())
            diags_.error(doc.nodes.empty() ? SourceLoc{} : doc.nodes.front().loc,
                         "no root: every node is somebody's child (a cycle?)");
        return;
    }
    std::string list;
    for (std::size_t i = 0; i < orphans.size() && i < 10; ++i)
        list += (i ? ", " : "") + tree_.nodes[orphans[i]].name;
    if (orphans.size() > 10) list += ", ...";
    diags_.error(tree_.nodes[orphans[0]].loc,
                 std::to_string(orphans.size()) + " nodes are nobody's child, so the root is ambiguous: " +
                     list + " (name it with `root: NAME` or `common: {root_child: NAME}`)");
}

void Expander::checkCycles() {
    const int n = static_cast<int>(tree_.nodes.size());
    // 0 = unknown, 1 = on the current parent chain, 2 = leads to a node without parent.
    std::vector<char> mark(n, 0);
    for (int i = 0; i < n; ++i) {
        std::vector<int> chain;
        int j = i;
        while (j >= 0 && mark[j] == 0) {
            mark[j] = 1;
            chain.push_back(j);
            j = tree_.nodes[j].parent;
        }
        if (j >= 0 && mark[j] == 1) {
            // chain[k + 1] is the parent of chain[k]: print the cycle parent -> child, from j back to j.
            std::string text = tree_.nodes[j].name;
            auto start = std::find(chain.begin(), chain.end(), j);
            for (auto it = chain.end(); --it != start;) text += " -> " + tree_.nodes[*it].name;
            text += " -> " + tree_.nodes[j].name;
            diags_.error(declaredAt(j), "cycle in the tree: " + text);
            inCycle_.insert(start, chain.end());
            // Break the edge j -> chain.back() so that later passes terminate.
            int last = chain.back();
            tree_.nodes[last].parent = -1;
            auto& kids = tree_.nodes[j].children;
            kids.erase(std::remove(kids.begin(), kids.end(), last), kids.end());
        }
        for (int c : chain) mark[c] = 2;
    }
}

const SourceLoc& Expander::declaredAt(int node) const {
    const TreeNode& n = tree_.nodes[node];
    if (n.instance >= 0 && tree_.instances[n.instance].rootNode == node)
        return tree_.instances[n.instance].loc;
    return n.loc;
}

Tree Expander::run(const Document& doc, Document* dropFrom) {
    tree_.variables = lib_.importedVariables;
    for (auto& v : declaredVariables(doc, diags_)) tree_.variables.push_back(std::move(v));
    // One node per declaration, and for a templated one the nodes its template declares (nested templates
    // and `unpack` make more): a million-node vector is not doubled while it is filled, and 10,000 latches'
    // 30,001 nodes do not take the room of 40,002.
    std::size_t expected = 0, instances = 0;
    for (const auto& nd : doc.nodes) {
        const std::string tname = nd.templateName();
        const TemplateDecl* t = tname.empty() ? nullptr : lib_.templates.find(tname);
        const Value* members = t ? t->body.find("nodes") : nullptr;
        expected += members && members->isMap() ? std::max<std::size_t>(1, members->entries().size()) : 1;
        instances += t ? 1 : 0;
    }
    tree_.nodes.reserve(std::min(expected, opt_.maxNodes));
    tree_.byName.reserve(std::min(expected, opt_.maxNodes));
    tree_.instances.reserve(instances);
    const auto rootDecl = std::find_if(doc.nodes.begin(), doc.nodes.end(), saysItIsTheRoot);
    const NodeDecl* byParent = rootDecl == doc.nodes.end() ? nullptr : &*rootDecl;
    for (std::size_t i = 0; i < doc.nodes.size(); ++i) {
        const NodeDecl& nd = doc.nodes[i];
        addNode(nd.name, nd.loc, nd.body, -1, 0);
        // Its instance holds what it needs (the arguments are copied): a hundred thousand latches' fields
        // are not held twice at the end of the expansion, when the expanded tree is largest.
        if (dropFrom && nd.isTemplated()) dropFrom->nodes[i].body = Value();
    }
    link(doc);
    checkCycles();
    chooseRoot(doc, byParent);
    if (tree_.root >= 0 && tree_.nodes[tree_.root].parent >= 0)
        diags_.warning(declaredAt(tree_.root),
                       "the root `" + tree_.nodes[tree_.root].name + "` has a parent: only its subtree runs");
    if (tree_.root >= 0) {
        std::vector<char> reached(tree_.nodes.size(), 0);
        std::vector<int> stack{tree_.root};
        while (!stack.empty()) {
            int k = stack.back();
            stack.pop_back();
            reached[k] = 1;
            for (int c : tree_.nodes[k].children) stack.push_back(c);
        }
        for (std::size_t i = 0; i < reached.size(); ++i)
            if (!reached[i] && tree_.nodes[i].parent < 0 && !inCycle_.count(static_cast<int>(i)))
                diags_.warning(declaredAt(static_cast<int>(i)),
                               "node `" + tree_.nodes[i].name +
                                   "` is not reachable from the root and never runs");
    }
    for (const auto& t : doc.templates)
        if (!usedTemplates_.count(t.name)) checkUnusedTemplate(t);
    tree_.samples = doc.samples;
    return std::move(tree_);
}

} // namespace

Tree expandDocument(const Document& doc, const Library& lib, Diagnostics& diags, const ExpandOptions& opt) {
    std::unique_lock<std::mutex> held;
    ExpandOptions o = opt;
    if (o.cache) {
        held = std::unique_lock(o.cache->inUse(), std::try_to_lock);
        if (!held.owns_lock()) o.cache = nullptr;
    }
    Expander e(lib, diags, o);
    Tree t = e.run(doc);
    if (o.cache) o.cache->endBuild();
    return t;
}

Tree expandDocumentDroppingDecls(Document& doc, const Library& lib, Diagnostics& diags,
                                 const ExpandOptions& opt) {
    ExpandOptions o = opt;
    o.cache = nullptr; // a kept expansion may share what is dropped; the CLI has no cache anyway
    Expander e(lib, diags, o);
    return e.run(doc, &doc);
}

bool expandInstanceOnce(const std::string& name, const SourceLoc& loc, const Value& body,
                        const TemplateDecl& t, Diagnostics& diags, InstanceExpansion& out) {
    const Library none;
    Expander e(none, diags, {});
    return e.expandOnce(name, loc, body, t, out);
}

} // namespace tp
