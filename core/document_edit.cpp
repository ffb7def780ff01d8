#include "document_edit.h"

#include "build.h"
#include "document_io.h"
#include "expander.h"
#include "node_type.h"
#include "state.h"
#include "template_library.h"
#include "yaml_emitter.h"
#include "yaml_reader.h"

#include <algorithm>
#include <cctype>
#include <functional>
#include <optional>
#include <unordered_map>
#include <unordered_set>

namespace tp {

namespace {

using NameSet = std::unordered_set<std::string>;
using RenameMap = std::unordered_map<std::string, std::string>;
using Index = std::unordered_map<std::string, std::size_t>; // name -> position in a NodeList

constexpr std::string_view kState = "__STATE__";

bool fail(std::string* error, std::string message) {
    if (error) *error = std::move(message);
    return false;
}

std::string q(std::string_view s) {
    return "`" + std::string(s) + "`";
}

bool isAlpha(char c) {
    return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}
// A character of an identifier after its first: the expression grammar allows dots (`pose.x`).
bool isNameChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
}
// What `~` needs after it to be substituted (SPEC §6.1).
bool isSubstChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

bool isIdentifier(std::string_view s) {
    return !s.empty() && isAlpha(s[0]) && std::all_of(s.begin(), s.end(), isNameChar);
}

// An argument name as the expander accepts it (no dots) and not a field of every node.
bool isArgName(std::string_view s) {
    return !s.empty() && isAlpha(s[0]) && std::all_of(s.begin(), s.end(), isSubstChar);
}
// Make Template keeps `parent` and `view` out although the expander takes them (ABTM-2's templates forward
// `parent: $parent`): on the instance they would also be its `parent` field, which follows the tree, and
// its view field.
bool isReservedArg(std::string_view s) {
    return s == "type" || s == "hide" || s == "color" || s == "parent" || s == "class" || s == "name" ||
           s == "view";
}

// A scalar text that a template's substitution would change: `$...` or `~x`.
bool substitutable(std::string_view s) {
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '$') return true;
        if (s[i] == '~' && i + 1 < s.size() && isSubstChar(s[i + 1])) return true;
    }
    return false;
}

Index indexOf(const NodeList& list) {
    Index idx;
    idx.reserve(list.size());
    for (std::size_t i = 0; i < list.size(); ++i) idx.emplace(list[i].name, i);
    return idx;
}

NodeDecl* findIn(NodeList& list, std::string_view name) {
    for (auto& n : list)
        if (n.name == name) return &n;
    return nullptr;
}
const NodeDecl* findIn(const NodeList& list, std::string_view name) {
    for (const auto& n : list)
        if (n.name == name) return &n;
    return nullptr;
}
std::ptrdiff_t positionOf(const NodeList& list, std::string_view name) {
    for (std::size_t i = 0; i < list.size(); ++i)
        if (list[i].name == name) return static_cast<std::ptrdiff_t>(i);
    return -1;
}

// ---- What kind of node, and where its children are written

enum class Kind { Control, Leaf, Templated, Unknown };

Kind kindOf(const NodeDecl& n) {
    if (n.isTemplated()) return Kind::Templated;
    std::optional<NodeType> t = parseNodeType(n.type());
    if (!t) return Kind::Unknown;
    return isControl(*t) ? Kind::Control : Kind::Leaf;
}

std::string kindWord(const NodeDecl& n) {
    std::optional<NodeType> t = parseNodeType(n.type());
    return t ? std::string(nodeTypeName(*t)) : std::string("node");
}

// A child reference: the scalar value of field `key` (item -1) or item `item` of its list.
struct Ref {
    std::string key;
    int item = -1;
    std::string name;
};

// Every place where `n` may name a child (filter by declared names for the children themselves).
std::vector<Ref> refsOf(const NodeDecl& n) {
    std::vector<Ref> out;
    const Kind k = kindOf(n);
    if (k == Kind::Leaf) return out;
    auto add = [&](const Value::Entry& e) {
        if (e.value.isScalar()) {
            out.push_back({e.key, -1, e.value.text()});
        } else if (e.value.isList()) {
            for (std::size_t i = 0; i < e.value.items().size(); ++i)
                if (e.value.items()[i].isScalar())
                    out.push_back({e.key, static_cast<int>(i), e.value.items()[i].text()});
        }
    };
    for (const auto& e : n.body.entries()) {
        if (k == Kind::Templated) {
            if (!isViewField(e.key)) add(e);
        } else if (e.key == "children") {
            add(e);
        }
    }
    return out;
}

std::vector<Ref> childRefs(const NodeDecl& n, const Index& declared) {
    std::vector<Ref> out;
    for (auto& r : refsOf(n))
        if (r.name != n.name && declared.count(r.name)) out.push_back(std::move(r));
    return out;
}

std::vector<std::string> childNames(const NodeDecl& n, const Index& declared) {
    std::vector<std::string> out;
    for (auto& r : childRefs(n, declared))
        if (std::find(out.begin(), out.end(), r.name) == out.end()) out.push_back(r.name);
    return out;
}

// The parent of `name` and the reference to it there; false if it has none.
bool findParent(const NodeList& list, const Index& declared, std::string_view name, std::size_t& parent,
                Ref& ref) {
    if (!declared.count(std::string(name))) return false;
    for (std::size_t i = 0; i < list.size(); ++i) {
        if (list[i].name == name) continue;
        for (auto& r : refsOf(list[i]))
            if (r.name == name) {
                parent = i;
                ref = std::move(r);
                return true;
            }
    }
    return false;
}

std::vector<std::string> subtreeOf(const NodeList& list, const Index& idx, std::string_view name) {
    std::vector<std::string> out;
    auto it = idx.find(std::string(name));
    if (it == idx.end()) return out;
    NameSet seen;
    std::vector<std::size_t> stack{it->second};
    while (!stack.empty()) {
        std::size_t i = stack.back();
        stack.pop_back();
        if (!seen.insert(list[i].name).second) continue;
        out.push_back(list[i].name);
        std::vector<std::string> kids = childNames(list[i], idx);
        for (auto k = kids.rbegin(); k != kids.rend(); ++k) stack.push_back(idx.at(*k));
    }
    return out;
}

// The Value at a reference (a scalar).
Value* refValue(NodeDecl& n, const Ref& r) {
    Value* v = n.body.find(r.key);
    if (!v) return nullptr;
    if (r.item < 0) return v->isScalar() ? v : nullptr;
    if (!v->isList() || r.item >= static_cast<int>(v->items().size())) return nullptr;
    return &v->items()[static_cast<std::size_t>(r.item)];
}

std::string slotWords(const NodeDecl& parent, const Ref& r) {
    return "the argument " + q(r.key) + " of the templated node " + q(parent.name);
}

// Removes the reference; a scalar argument of a templated node cannot be removed.
bool removeRef(NodeDecl& parent, const Ref& r, std::string* error) {
    Value* v = parent.body.find(r.key);
    if (!v) return true;
    if (r.item >= 0) {
        v->items().erase(v->items().begin() + r.item);
        return true;
    }
    if (kindOf(parent) == Kind::Templated)
        return fail(error, q(r.name) + " is " + slotWords(parent, r) + ": replace or delete " +
                               q(parent.name) + " instead");
    *v = Value::list(v->loc);
    return true;
}

// The list that new children of `parent` go into (made or converted to a list when needed).
Value* childList(NodeDecl& parent, std::string* error) {
    switch (kindOf(parent)) {
    case Kind::Leaf:
        fail(error, q(parent.name) + " is " + (parent.type() == "action" ? "an" : "a") + " " +
                        kindWord(parent) + ": it cannot have children");
        return nullptr;
    case Kind::Unknown:
        fail(error, q(parent.name) + " has no valid type, so it cannot have children");
        return nullptr;
    case Kind::Templated: {
        Value* c = parent.body.find("children");
        if (c && c->isList()) return c;
        fail(error, "the templated node " + q(parent.name) +
                        " has no `children` list argument: its children are its arguments");
        return nullptr;
    }
    case Kind::Control:
        break;
    }
    Value* c = parent.body.find("children");
    if (!c) {
        parent.body.set("children", Value::list());
        return parent.body.find("children");
    }
    if (c->isNull()) {
        *c = Value::list(c->loc);
    } else if (c->isScalar()) {
        Value l = Value::list(c->loc);
        l.push(*c);
        *c = std::move(l);
    } else if (!c->isList()) {
        fail(error, "`children` of " + q(parent.name) + " is not a list");
        return nullptr;
    }
    return c;
}

bool insertRef(NodeDecl& parent, const std::string& child, int index, std::string* error) {
    Value* list = childList(parent, error);
    if (!list) return false;
    const int size = static_cast<int>(list->items().size());
    if (index < -1 || index > size)
        return fail(error, "position " + std::to_string(index) + " is out of range: " + q(parent.name) +
                               " has " + std::to_string(size) + " children");
    list->items().insert(index < 0 ? list->items().end() : list->items().begin() + index,
                         Value::scalar(child));
    return true;
}

// ---- `parent:` fields (ABTM-2)

bool isRootMarker(const Value* p) {
    return p && (p->isNull() || (p->isScalar() && p->text().empty() && p->quoted));
}
Value rootMarker() {
    Value v = Value::scalar("");
    v.quoted = true;
    return v;
}
// A node's `parent:` field, if it has one, names its new parent (removed for a top-level node).
void updateParentField(NodeDecl& n, std::string_view parent) {
    Value* p = n.body.find("parent");
    if (!p) return;
    if (parent.empty())
        n.body.remove("parent");
    else
        *p = Value::scalar(std::string(parent));
}

// Where a new declaration for a node under `parent` goes: after the last declaration of its subtree.
std::size_t declarationSlot(const NodeList& list, std::string_view parent) {
    if (parent.empty()) return list.size();
    Index idx = indexOf(list);
    std::size_t last = 0;
    bool any = false;
    for (const auto& n : subtreeOf(list, idx, parent)) {
        last = std::max(last, idx.at(n));
        any = true;
    }
    return any ? last + 1 : list.size();
}

// ---- Renaming references

// Replaces every `__STATE__X` (a whole identifier, X a key of `map`) in `s`. X is the longest run of
// identifier characters after `__STATE__`, starting with `~` or `$` in a template.
bool renameStateRefs(std::string& s, const RenameMap& map) {
    if (map.empty() || s.find(kState) == std::string::npos) return false;
    std::string out;
    bool changed = false;
    std::size_t i = 0, copied = 0;
    while ((i = s.find(kState, i)) != std::string::npos) {
        if (i > 0 && (isNameChar(s[i - 1]) || s[i - 1] == '~' || s[i - 1] == '$')) {
            ++i;
            continue;
        }
        const std::size_t start = i + kState.size();
        std::size_t j = start;
        if (j < s.size() && (s[j] == '~' || s[j] == '$')) ++j;
        while (j < s.size() && isNameChar(s[j])) ++j;
        if (auto it = map.find(s.substr(start, j - start)); it != map.end()) {
            out.append(s, copied, start - copied);
            out += it->second;
            copied = j;
            changed = true;
        }
        i = j;
    }
    if (changed) {
        out.append(s, copied, std::string::npos);
        s = std::move(out);
    }
    return changed;
}

void renameKey(std::string& key, const RenameMap& map) {
    renameStateRefs(key, map);
}

// `__STATE__` references in every scalar and key of `v`; with `exact`, a scalar (or list item) that is
// exactly a renamed name is renamed too.
void renameValue(Value& v, const RenameMap& map, bool exact) {
    switch (v.kind()) {
    case Value::Kind::Null:
        return;
    case Value::Kind::Scalar: {
        if (exact) {
            if (auto it = map.find(v.text()); it != map.end()) {
                v.setText(it->second);
                return;
            }
        }
        std::string t = v.text();
        if (renameStateRefs(t, map)) v.setText(std::move(t));
        return;
    }
    case Value::Kind::List:
        for (auto& item : v.items()) renameValue(item, map, exact);
        return;
    case Value::Kind::Map:
        for (auto& e : v.entries()) {
            renameKey(e.key, map);
            renameValue(e.value, map, false);
        }
        return;
    }
}

// Every reference inside one node's fields (not its own name): children items, `parent:`, a templated
// node's arguments that are exactly a name, and `__STATE__` references anywhere.
void renameRefsInBody(Value& body, bool templated, const RenameMap& map) {
    if (map.empty()) return;
    for (auto& e : body.entries()) {
        const bool exact = e.key == "children" || e.key == "parent" || (templated && !isViewField(e.key));
        renameKey(e.key, map);
        renameValue(e.value, map, exact);
    }
}
void renameRefsInNode(NodeDecl& n, const RenameMap& map) {
    renameRefsInBody(n.body, n.isTemplated(), map);
}

void renameVariableKeys(Value& v, const RenameMap& map) {
    if (v.isMap())
        for (auto& e : v.entries()) renameKey(e.key, map);
}

// The document's own references outside nodes: root designators, samples, variable declarations.
void renameDocumentRefs(Document& d, const RenameMap& map) {
    if (d.root.isScalar())
        if (auto it = map.find(d.root.text()); it != map.end()) d.root.setText(it->second);
    if (d.common.isMap())
        if (Value* rc = d.common.find("root_child"); rc && rc->isScalar())
            if (auto it = map.find(rc->text()); it != map.end()) rc->setText(it->second);
    if (d.samples.isList())
        for (auto& s : d.samples.items()) renameVariableKeys(s, map);
    renameVariableKeys(d.vars, map);
    renameVariableKeys(d.set, map);
    if (d.variables.isMap())
        for (auto& e : d.variables.entries()) renameValue(e.value, map, false);
}

// ---- Root designators

// Points `root:` and `common.root_child` that name `oldRoot` at `newRoot` (removes them for "").
void retargetRoot(Document& d, const std::string& oldRoot, const std::string& newRoot) {
    if (d.root.isScalar() && d.root.text() == oldRoot) {
        if (newRoot.empty())
            d.root = Value();
        else
            d.root.setText(newRoot);
    }
    if (d.common.isMap())
        if (Value* rc = d.common.find("root_child"); rc && rc->isScalar() && rc->text() == oldRoot) {
            if (newRoot.empty()) {
                d.common.remove("root_child");
                if (d.common.entries().empty()) d.common = Value();
            } else {
                rc->setText(newRoot);
            }
        }
}

void markRoot(NodeList& list, const std::string& name) {
    if (NodeDecl* n = findIn(list, name); n && !isRootMarker(n->body.find("parent")))
        n->body.set("parent", rootMarker());
}

// ---- Names

std::string nextFree(std::string_view base, const std::function<bool(const std::string&)>& taken) {
    std::string b(base);
    if (b.empty()) b = "node";
    if (!taken(b)) return b;
    std::string stem = b;
    long start = 2;
    std::size_t us = b.rfind('_');
    if (us != std::string::npos && us + 1 < b.size() && us > 0 && b[us + 1] != '0' && b.size() - us <= 9 &&
        std::all_of(b.begin() + static_cast<std::ptrdiff_t>(us) + 1, b.end(),
                    [](char c) { return std::isdigit(static_cast<unsigned char>(c)); })) {
        long n = std::stol(b.substr(us + 1));
        if (n >= 2) {
            stem = b.substr(0, us);
            start = n + 1;
        }
    }
    for (long k = start;; ++k) {
        std::string c = stem + "_" + std::to_string(k);
        if (!taken(c)) return c;
    }
}

Library localLibrary(const Document& doc) {
    Library lib;
    lib.templates = builtinTemplates();
    for (const auto& t : doc.templates) lib.templates.add(t, doc.path);
    return lib;
}

// The maps of nodes a template writes as they are written: `nodes` and each `unpack` section's.
std::vector<const Value*> templateNodeMaps(const TemplateDecl& t) {
    std::vector<const Value*> out;
    if (const Value* n = t.body.find("nodes"); n && n->isMap()) out.push_back(n);
    if (const Value* u = t.body.find("unpack"); u && u->isMap())
        for (const auto& section : u->entries())
            if (const Value* n = section.value.find("nodes"); n && n->isMap()) out.push_back(n);
    return out;
}

void addTemplateNames(const TemplateDecl& t, NameSet& out) {
    for (const Value* nodes : templateNodeMaps(t))
        for (const auto& e : nodes->entries()) out.insert(e.key);
}

// Every name a document uses for a node: its own, its templates' (as written) and its expansion's.
NameSet takenNames(const Document& doc, const Tree& expanded) {
    NameSet out;
    for (const auto& n : doc.nodes) out.insert(n.name);
    for (const auto& t : doc.templates) addTemplateNames(t, out);
    for (const auto& n : expanded.nodes) out.insert(n.name);
    for (const auto& in : expanded.instances) out.insert(in.name);
    return out;
}

NameSet takenNames(const Document& doc) {
    Library lib = localLibrary(doc);
    Diagnostics ignored;
    return takenNames(doc, expandDocument(doc, lib, ignored));
}

// The primary nodes every instance of the document's expansion makes, in order, by instance name.
std::unordered_map<std::string, std::vector<std::string>> instanceMembers(const Document& doc) {
    Library lib = localLibrary(doc);
    Diagnostics ignored;
    Tree tree = expandDocument(doc, lib, ignored);
    std::unordered_map<std::string, std::vector<std::string>> out;
    for (const auto& in : tree.instances) {
        std::vector<std::string> names;
        for (int m : in.members) names.push_back(tree.nodes[m].name);
        out.emplace(in.name, std::move(names));
    }
    return out;
}

// What the expansion now names differently: for every instance of `before` (renamed through `instances`
// in `after`) that makes as many nodes as before, each member whose name changed. Entries of `instances`
// themselves are left out.
RenameMap memberRenames(const Document& before, const Document& after, const RenameMap& instances) {
    RenameMap out;
    auto a = instanceMembers(before), b = instanceMembers(after);
    for (const auto& [name, members] : a) {
        auto r = instances.find(name);
        auto it = b.find(r == instances.end() ? name : r->second);
        if (it == b.end() || it->second.size() != members.size()) continue;
        for (std::size_t i = 0; i < members.size(); ++i)
            if (members[i] != it->second[i] && !instances.count(members[i]))
                out.emplace(members[i], it->second[i]);
    }
    return out;
}

std::string firstError(const Diagnostics& d) {
    for (const auto& x : d.all())
        if (x.severity == Severity::Error) return x.message;
    return d.all().empty() ? std::string("unknown error") : d.all().front().message;
}

int buildErrorCount(const Document& d, std::string* first) {
    auto b = buildFromText(saveDocument(d), d.path.empty() ? std::string("document.yaml") : d.path);
    if (first) *first = b->diags.hasErrors() ? firstError(b->diags) : std::string();
    return b->diags.errorCount();
}

// Runs `op` on a copy of `target`; the copy replaces it only when `op` succeeds.
template <class T, class Op> bool atomically(T& target, Op&& op) {
    T work = target;
    if (!op(work)) return false;
    target = std::move(work);
    return true;
}

void fillDefaults(NodeDecl& n) {
    std::optional<NodeType> t = parseNodeType(n.type());
    if (!t || n.isTemplated()) return;
    if (*t == NodeType::Action) {
        if (!n.body.find("assign") && !n.body.find("expr")) n.body.set("assign", Value::map());
    } else if (*t == NodeType::Condition) {
        if (!n.body.find("S") && !n.body.find("F") && !n.body.find("R") && !n.body.find("expr"))
            n.body.set("S", Value::scalar("default"));
    } else if (!n.body.find("children")) {
        n.body.set("children", Value::list());
    }
}

std::string nameRule(std::string_view name) {
    return q(name) + " is not a valid node name (letters, digits, `_` and `.`, not starting with a digit)";
}

bool isDollarName(std::string_view s) {
    return s == "$name";
}

} // namespace

// ---- Template collections -------------------------------------------------------------------------

NodeList templateNodes(const TemplateDecl& t) {
    NodeList out;
    if (const Value* n = t.body.find("nodes"); n && n->isMap())
        for (const auto& e : n->entries()) out.push_back({e.key, e.keyLoc, e.value});
    return out;
}

void setTemplateNodes(TemplateDecl& t, NodeList nodes) {
    Value* existing = t.body.find("nodes");
    Value m = Value::map(existing ? existing->loc : SourceLoc{});
    for (auto& n : nodes) m.entries().push_back({std::move(n.name), n.loc, std::move(n.body)});
    if (existing)
        *existing = std::move(m);
    else
        t.body.set("nodes", std::move(m));
}

// ---- Names and queries ----------------------------------------------------------------------------

bool isValidNodeName(std::string_view name, bool inTemplate) {
    if (isIdentifier(name)) return true;
    if (!inTemplate || name.size() < 2) return false;
    if (name[0] == '~') return isSubstChar(name[1]) && std::all_of(name.begin() + 1, name.end(), isNameChar);
    if (name[0] == '$') return isArgName(name.substr(1));
    return false;
}

std::string uniqueName(const Document& doc, std::string_view base) {
    NameSet taken = takenNames(doc);
    return nextFree(base, [&](const std::string& s) { return taken.count(s) > 0; });
}

std::string uniqueName(const Document& doc, const Tree& expanded, std::string_view base) {
    // The names takenNames(doc, expanded) would collect, asked one candidate at a time: a set of every
    // name of a 20,000-node tree costs more than the edit that wants one new name.
    const auto declaredBy = [](const TemplateDecl& t, const std::string& name) {
        const std::vector<const Value*> maps = templateNodeMaps(t);
        return std::any_of(maps.begin(), maps.end(), [&](const Value* nodes) { return nodes->find(name); });
    };
    return nextFree(base, [&](const std::string& s) {
        if (expanded.find(s) >= 0 || expanded.instanceByName.count(s) > 0 || doc.findNode(s)) return true;
        return std::any_of(doc.templates.begin(), doc.templates.end(),
                           [&](const TemplateDecl& t) { return declaredBy(t, s); });
    });
}

std::string uniqueName(const NodeList& list, std::string_view base) {
    Index idx = indexOf(list);
    return nextFree(base, [&](const std::string& s) { return idx.count(s) > 0; });
}

std::string parentOf(const NodeList& list, std::string_view name) {
    Index idx = indexOf(list);
    std::size_t p = 0;
    Ref r;
    return findParent(list, idx, name, p, r) ? list[p].name : std::string();
}

std::vector<std::string> childrenOf(const NodeList& list, std::string_view name) {
    const NodeDecl* n = findIn(list, name);
    if (!n) return {};
    return childNames(*n, indexOf(list));
}

std::vector<std::string> subtree(const NodeList& list, std::string_view name) {
    return subtreeOf(list, indexOf(list), name);
}

std::string rootOf(const Document& doc) {
    if (doc.common.isMap())
        if (const Value* rc = doc.common.find("root_child"); rc && rc->isScalar())
            return doc.findNode(rc->text()) ? rc->text() : std::string();
    for (const auto& n : doc.nodes)
        if (isRootMarker(n.body.find("parent"))) return n.name;
    if (doc.root.isScalar()) return doc.findNode(doc.root.text()) ? doc.root.text() : std::string();
    Index idx = indexOf(doc.nodes);
    NameSet hasParent;
    for (const auto& n : doc.nodes)
        for (const auto& c : childNames(n, idx)) hasParent.insert(c);
    std::string only;
    for (const auto& n : doc.nodes)
        if (!hasParent.count(n.name)) {
            if (!only.empty()) return {};
            only = n.name;
        }
    return only;
}

// ---- Adding and restructuring ---------------------------------------------------------------------

NodeDecl newNode(std::string name, std::string type) {
    NodeDecl n;
    n.name = std::move(name);
    n.body = Value::map();
    n.body.set("type", Value::scalar(std::move(type)));
    fillDefaults(n);
    return n;
}

bool addNode(NodeList& list, NodeDecl node, std::string_view parent, int index, std::string* error) {
    if (!isValidNodeName(node.name, true)) return fail(error, nameRule(node.name));
    Index idx = indexOf(list);
    if (idx.count(node.name)) return fail(error, "a node named " + q(node.name) + " already exists");
    if (!node.body.isMap()) node.body = Value::map();
    const std::string type = node.type();
    if (type.empty()) return fail(error, "the new node " + q(node.name) + " has no `type`");
    if (!node.isTemplated() && !parseNodeType(type))
        return fail(error,
                    "unknown node type " + q(type) +
                        " (expected sequence, selector, skipper, parallel, action, condition or t/NAME)");
    fillDefaults(node);
    if (node.isTemplated()) {
        for (const auto& r : refsOf(node))
            if (idx.count(r.name))
                return fail(error, "the argument " + q(r.key) + " of the new node names the existing node " +
                                       q(r.name) + ": use insertParent to put a templated node above a node");
    } else if (const Value* c = node.body.find("children"); c && !(c->isList() && c->items().empty())) {
        return fail(error, "a new node starts without children: add or move them into " + q(node.name) +
                               " afterwards");
    }
    return atomically(list, [&](NodeList& work) {
        if (!parent.empty()) {
            NodeDecl* p = findIn(work, parent);
            if (!p) return fail(error, "there is no node named " + q(parent));
            if (!insertRef(*p, node.name, index, error)) return false;
            if (p->body.find("parent") && !node.body.find("parent"))
                node.body.set("parent", Value::scalar(std::string(parent)));
        }
        updateParentField(node, parent);
        std::size_t at = declarationSlot(work, parent);
        work.insert(work.begin() + static_cast<std::ptrdiff_t>(std::min(at, work.size())), std::move(node));
        return true;
    });
}

bool insertParent(NodeList& list, std::string_view node, NodeDecl newParent, std::string* error) {
    Index idx = indexOf(list);
    if (!idx.count(std::string(node))) return fail(error, "there is no node named " + q(node));
    if (isDollarName(node))
        return fail(error, "`$name` is the node the instance's parent ticks: it cannot get a parent");
    if (!isValidNodeName(newParent.name, true)) return fail(error, nameRule(newParent.name));
    if (idx.count(newParent.name))
        return fail(error, "a node named " + q(newParent.name) + " already exists");
    if (!newParent.body.isMap()) newParent.body = Value::map();
    const std::string n(node);
    switch (kindOf(newParent)) {
    case Kind::Control:
        if (const Value* c = newParent.body.find("children"); c && !(c->isList() && c->items().empty()))
            return fail(error, "the new parent " + q(newParent.name) + " must come without children");
        newParent.body.set("children", Value::list());
        newParent.body.find("children")->push(Value::scalar(n));
        break;
    case Kind::Templated: {
        std::vector<Ref> refs = childRefs(newParent, idx);
        if (refs.size() != 1 || refs[0].name != n)
            return fail(error, "the templated node " + q(newParent.name) + " must name " + q(node) +
                                   " in one of its arguments, and no other node");
        break;
    }
    case Kind::Leaf:
        return fail(error, "a new parent must be a control node or a templated node, not " +
                               std::string(newParent.type() == "action" ? "an " : "a ") +
                               kindWord(newParent));
    case Kind::Unknown:
        return fail(error, "the new parent " + q(newParent.name) + " has no valid type");
    }
    return atomically(list, [&](NodeList& work) {
        Index widx = indexOf(work);
        std::size_t p = 0;
        Ref ref;
        if (findParent(work, widx, node, p, ref)) refValue(work[p], ref)->setText(newParent.name);
        NodeDecl& child = work[widx.at(n)];
        if (const Value* pf = child.body.find("parent")) {
            if (!newParent.body.find("parent")) newParent.body.set("parent", *pf);
            child.body.set("parent", Value::scalar(newParent.name));
        }
        work.insert(work.begin() + static_cast<std::ptrdiff_t>(widx.at(n)), std::move(newParent));
        return true;
    });
}

bool insertParent(Document& doc, std::string_view node, NodeDecl newParent, std::string* error) {
    const std::string wrapper = newParent.name;
    return atomically(doc, [&](Document& work) {
        if (!insertParent(work.nodes, node, std::move(newParent), error)) return false;
        retargetRoot(work, std::string(node), wrapper);
        return true;
    });
}

bool deleteSubtree(NodeList& list, std::string_view name, std::string* error) {
    Index idx = indexOf(list);
    if (!idx.count(std::string(name))) return fail(error, "there is no node named " + q(name));
    if (isDollarName(name)) return fail(error, "`$name` is the template's root: a template cannot lose it");
    std::vector<std::string> gone = subtreeOf(list, idx, name);
    NameSet goneSet(gone.begin(), gone.end());
    return atomically(list, [&](NodeList& work) {
        std::size_t p = 0;
        Ref ref;
        if (findParent(work, idx, name, p, ref) && !removeRef(work[p], ref, error)) return false;
        std::erase_if(work, [&](const NodeDecl& n) { return goneSet.count(n.name) > 0; });
        for (auto& n : work)
            if (Value* c = n.body.find("children"); c && c->isList())
                std::erase_if(c->items(),
                              [&](const Value& v) { return v.isScalar() && goneSet.count(v.text()); });
        return true;
    });
}

bool deleteSubtree(Document& doc, std::string_view name, std::string* error) {
    std::vector<std::string> gone = subtree(doc.nodes, name);
    return atomically(doc, [&](Document& work) {
        if (!deleteSubtree(work.nodes, name, error)) return false;
        for (const auto& g : gone) retargetRoot(work, g, "");
        return true;
    });
}

bool deleteKeepChildren(NodeList& list, std::string_view name, std::string* error) {
    Index idx = indexOf(list);
    if (!idx.count(std::string(name))) return fail(error, "there is no node named " + q(name));
    if (isDollarName(name)) return fail(error, "`$name` is the template's root: a template cannot lose it");
    const NodeDecl& self = list[idx.at(std::string(name))];
    std::vector<std::string> kids = childNames(self, idx);
    const Value* selfParentField = self.body.find("parent");
    const bool hasSelfParentField = selfParentField != nullptr;
    const Value selfParent = hasSelfParentField ? *selfParentField : Value();
    return atomically(list, [&](NodeList& work) {
        std::size_t p = 0;
        Ref ref;
        std::string parentName;
        if (findParent(work, idx, name, p, ref)) {
            parentName = work[p].name;
            Value* field = work[p].body.find(ref.key);
            if (ref.item >= 0) {
                auto& items = field->items();
                auto at = items.erase(items.begin() + ref.item);
                std::vector<Value> spliced;
                for (const auto& k : kids) spliced.push_back(Value::scalar(k));
                items.insert(at, spliced.begin(), spliced.end());
            } else if (kids.size() == 1) {
                field->setText(kids[0]);
            } else if (kindOf(work[p]) != Kind::Templated) {
                Value l = Value::list(field->loc);
                for (const auto& k : kids) l.push(Value::scalar(k));
                *field = std::move(l);
            } else {
                return fail(error, q(name) + " is " + slotWords(work[p], ref) +
                                       ", so it needs exactly one child " + "to take its place (it has " +
                                       std::to_string(kids.size()) + ")");
            }
        } else if (kids.size() > 1) {
            return fail(error, q(name) + " has no parent: its " + std::to_string(kids.size()) +
                                   " children would each become a root");
        }
        for (const auto& k : kids) {
            NodeDecl* kid = findIn(work, k);
            if (!kid->body.find("parent")) continue;
            if (hasSelfParentField)
                kid->body.set("parent", selfParent);
            else
                updateParentField(*kid, parentName);
        }
        work.erase(work.begin() + positionOf(work, name));
        return true;
    });
}

bool deleteKeepChildren(Document& doc, std::string_view name, std::string* error) {
    std::vector<std::string> kids = childrenOf(doc.nodes, name);
    if (kids.empty() && doc.findNode(name) && rootOf(doc) == name)
        return fail(error, q(name) + " is the root and has no children: delete it with its subtree instead");
    const NodeDecl* self = doc.findNode(name);
    const bool markedRoot = self && isRootMarker(self->body.find("parent"));
    return atomically(doc, [&](Document& work) {
        if (!deleteKeepChildren(work.nodes, name, error)) return false;
        const std::string heir = kids.size() == 1 ? kids[0] : std::string();
        if (markedRoot && !heir.empty() && parentOf(work.nodes, heir).empty()) markRoot(work.nodes, heir);
        retargetRoot(work, std::string(name), heir);
        return true;
    });
}

bool moveNode(NodeList& list, std::string_view name, std::string_view newParent, int index,
              std::string* error) {
    Index idx = indexOf(list);
    const std::string n(name);
    if (!idx.count(n)) return fail(error, "there is no node named " + q(name));
    if (!newParent.empty() && !idx.count(std::string(newParent)))
        return fail(error, "there is no node named " + q(newParent));
    if (isDollarName(name) && !newParent.empty())
        return fail(error, "`$name` is the template's root: it cannot move under another node");
    if (!newParent.empty()) {
        std::vector<std::string> below = subtreeOf(list, idx, name);
        if (std::find(below.begin(), below.end(), std::string(newParent)) != below.end())
            return fail(error, newParent == name
                                   ? "a node cannot move under itself"
                                   : "cannot move " + q(name) + " under its own descendant " + q(newParent));
    }
    return atomically(list, [&](NodeList& work) {
        std::size_t p = 0;
        Ref ref;
        const bool hasParent = findParent(work, idx, name, p, ref);
        if (hasParent && work[p].name == newParent) {
            // Same parent: only the position changes.
            if (ref.item < 0) {
                if (index == -1 || index == 0) return true;
                return fail(error, q(name) + " is " + slotWords(work[p], ref) + ": its place is fixed");
            }
            auto& items = work[p].body.find(ref.key)->items();
            Value moved = items[static_cast<std::size_t>(ref.item)];
            items.erase(items.begin() + ref.item);
            const int size = static_cast<int>(items.size());
            if (index < -1 || index > size)
                return fail(error, "position " + std::to_string(index) + " is out of range: " + q(newParent) +
                                       " has " + std::to_string(size + 1) + " children");
            items.insert(index < 0 ? items.end() : items.begin() + index, std::move(moved));
            return true;
        }
        if (!hasParent && newParent.empty()) return true;
        if (hasParent && !removeRef(work[p], ref, error)) return false;
        if (!newParent.empty() && !insertRef(*findIn(work, newParent), n, index, error)) return false;
        updateParentField(*findIn(work, name), newParent);
        return true;
    });
}

bool moveNode(Document& doc, std::string_view name, std::string_view newParent, int index,
              std::string* error) {
    const NodeDecl* self = doc.findNode(name);
    const bool markedRoot = self && isRootMarker(self->body.find("parent"));
    return atomically(doc, [&](Document& work) {
        if (!moveNode(work.nodes, name, newParent, index, error)) return false;
        if (newParent.empty()) return true;
        // The top of the node's new chain of parents is where the tree now starts.
        std::string top(name);
        NameSet seen{top};
        for (std::string up = parentOf(work.nodes, top); !up.empty() && seen.insert(up).second;
             up = parentOf(work.nodes, up))
            top = up;
        if (markedRoot) markRoot(work.nodes, top);
        retargetRoot(work, std::string(name), top);
        return true;
    });
}

bool moveAmongSiblings(NodeList& list, std::string_view name, int delta, std::string* error) {
    Index idx = indexOf(list);
    if (!idx.count(std::string(name))) return fail(error, "there is no node named " + q(name));
    std::size_t p = 0;
    Ref ref;
    if (!findParent(list, idx, name, p, ref))
        return fail(error, q(name) + " has no parent, so it has no siblings");
    if (ref.item < 0) return fail(error, q(name) + " is " + slotWords(list[p], ref) + ": its place is fixed");
    if (delta == 0) return true;
    const int size = static_cast<int>(list[p].body.find(ref.key)->items().size());
    const int to = ref.item + delta;
    if (to < 0) return fail(error, q(name) + " is already the first child of " + q(list[p].name));
    if (to >= size) return fail(error, q(name) + " is already the last child of " + q(list[p].name));
    auto& items = list[p].body.find(ref.key)->items();
    Value moved = std::move(items[static_cast<std::size_t>(ref.item)]);
    items.erase(items.begin() + ref.item);
    items.insert(items.begin() + to, std::move(moved));
    return true;
}

// ---- Fields ---------------------------------------------------------------------------------------

bool changeType(NodeList& list, std::string_view name, std::string_view type, std::string* error) {
    NodeDecl* n = findIn(list, name);
    if (!n) return fail(error, "there is no node named " + q(name));
    if (kindOf(*n) != Kind::Control)
        return fail(error, "only a control node changes its type this way, and " + q(name) + " is " +
                               (n->isTemplated() ? std::string("a templated node") : q(n->type())));
    std::optional<NodeType> t = parseNodeType(type);
    if (!t || !isControl(*t))
        return fail(error, q(type) + " is not a control node type (sequence, selector, skipper, parallel)");
    n->body.find("type")->setText(std::string(type));
    return true;
}

bool setField(NodeList& list, std::string_view name, std::string_view key, Value value, std::string* error) {
    Index idx = indexOf(list);
    auto it = idx.find(std::string(name));
    if (it == idx.end()) return fail(error, "there is no node named " + q(name));
    if (key.empty()) return fail(error, "a field needs a name");
    if (key == "type")
        return fail(error, "the type is changed with changeType (a control node) or not at all");
    if (key == "children") return fail(error, "children are changed by adding, moving and deleting nodes");
    if (key == "parent") return fail(error, "the `parent` field follows the tree: move the node instead");
    const NodeDecl& n = list[it->second];
    if (n.isTemplated() && !isViewField(key)) {
        if (value.isMap() || (value.isList() && std::any_of(value.items().begin(), value.items().end(),
                                                            [](const Value& v) { return !v.isScalar(); })))
            return fail(error, "an argument of a templated node is a text or a list of texts");
        std::vector<std::string> names;
        if (value.isScalar()) names.push_back(value.text());
        for (const auto& v : value.items()) names.push_back(v.text());
        std::vector<std::string> above;
        for (std::string up = parentOf(list, name); !up.empty() && above.size() <= list.size();
             up = parentOf(list, up))
            above.push_back(up);
        for (const auto& c : names) {
            if (!idx.count(c)) continue;
            if (c == name || std::find(above.begin(), above.end(), c) != above.end())
                return fail(error, q(c) + " is above " + q(name) + ", so it cannot be its argument");
            std::size_t p = 0;
            Ref r;
            if (findParent(list, idx, c, p, r) && list[p].name != name)
                return fail(error, "the node " + q(c) + " already has the parent " + q(list[p].name));
        }
    }
    list[it->second].body.set(std::string(key), std::move(value));
    return true;
}

bool removeField(NodeList& list, std::string_view name, std::string_view key, std::string* error) {
    NodeDecl* n = findIn(list, name);
    if (!n) return fail(error, "there is no node named " + q(name));
    if (key == "type" || key == "children" || key == "parent")
        return fail(error, "the field " + q(key) + " is kept by the structural operations");
    if (!n->body.find(key)) return fail(error, q(name) + " has no field " + q(key));
    n->body.remove(key);
    return true;
}

bool switchConditionStyle(NodeList& list, std::string_view name, std::string* error) {
    NodeDecl* n = findIn(list, name);
    if (!n) return fail(error, "there is no node named " + q(name));
    if (n->type() != "condition") return fail(error, q(name) + " is not a condition");
    Value& b = n->body;
    const char* const rules[] = {"F", "S", "R"}; // in the order they are tried
    const bool hasRules = b.find("S") || b.find("F") || b.find("R");
    Value out = b;
    if (!hasRules) {
        const Value* e = b.find("expr");
        if (!e || !e->isScalar()) return fail(error, q(name) + " has neither S, F, R nor expr");
        const auto stateOf = [&](const char* key, const char* absent) {
            const Value* v = b.find(key);
            const std::optional<State> s = v && v->isScalar() ? parseState(v->text()) : std::nullopt;
            return std::string(1, stateLetter(s ? *s : *parseState(absent)));
        };
        const std::string yes = stateOf("true_state", "S"), no = stateOf("false_state", "R");
        if ((b.find("true_state") && yes == "U") || (b.find("false_state") && no == "U"))
            return fail(error, "S, F, R cannot return UNDEFINED: give true_state and false_state a state");
        out.remove("expr");
        out.remove("true_state");
        out.remove("false_state");
        if (yes == no) {
            out.set(yes, Value::scalar("default"));
        } else {
            out.set(yes, *e);
            out.set(no, Value::scalar("default"));
        }
    } else {
        if (b.find("expr") || b.find("true_state") || b.find("false_state"))
            return fail(error, q(name) + " has both styles: remove one first");
        std::string expr, yes, no;
        for (const char* r : rules) {
            const Value* v = b.find(r);
            if (!v) continue;
            if (!v->isScalar())
                return fail(error, "the " + std::string(r) + " of " + q(name) + " is not a text");
            if (v->text() == "default") {
                if (no.empty()) no = r; // the first written `default` decides
            } else if (!expr.empty()) {
                return fail(error, "two of S, F, R have expressions: the expr style has one");
            } else {
                expr = v->text();
                yes = r;
            }
        }
        if (no.empty()) no = "R"; // no default: R
        if (expr.empty()) {
            expr = "1"; // only a default: always that state
            yes = no;
        }
        for (const char* r : rules) out.remove(r);
        out.set("expr", Value::scalar(expr));
        out.set("true_state", Value::scalar(yes));
        out.set("false_state", Value::scalar(no));
    }
    b = std::move(out);
    return true;
}

// ---- Renaming -------------------------------------------------------------------------------------

namespace {
bool renameNodeIn(Document& doc, const Tree* expanded, std::string_view oldName, std::string_view newName,
                  std::string* error) {
    if (!doc.findNode(oldName)) return fail(error, "there is no node named " + q(oldName));
    if (oldName == newName) return true;
    if (!isIdentifier(newName)) return fail(error, nameRule(newName));
    NameSet taken = expanded ? takenNames(doc, *expanded) : takenNames(doc);
    taken.erase(std::string(oldName));
    if (taken.count(std::string(newName))) return fail(error, "the name " + q(newName) + " is already used");
    const RenameMap map{{std::string(oldName), std::string(newName)}};
    Document work = doc;
    for (auto& n : work.nodes) {
        if (n.name == oldName) n.name = newName;
        renameRefsInNode(n, map);
    }
    renameDocumentRefs(work, map);
    // Names the expansion makes from the old name (`_old_mask`), referred to from the document. Only an
    // instance's name is part of its members' names: a primary node's rename needs no expansion (two
    // expansions of a 20,000-node tree took a third of a second).
    if (doc.findNode(oldName)->isTemplated()) {
        const RenameMap made = memberRenames(doc, work, map);
        for (auto& n : work.nodes) renameRefsInNode(n, made);
        renameDocumentRefs(work, made);
    }
    doc = std::move(work);
    return true;
}
} // namespace

bool renameNode(Document& doc, std::string_view oldName, std::string_view newName, std::string* error) {
    return renameNodeIn(doc, nullptr, oldName, newName, error);
}

bool renameNode(Document& doc, const Tree& expanded, std::string_view oldName, std::string_view newName,
                std::string* error) {
    return renameNodeIn(doc, &expanded, oldName, newName, error);
}

bool renameInTemplate(TemplateDecl& t, std::string_view oldName, std::string_view newName,
                      std::string* error) {
    NodeList nodes = templateNodes(t);
    if (!findIn(nodes, oldName)) return fail(error, "template " + q(t.name) + " has no node " + q(oldName));
    if (oldName == newName) return true;
    if (isDollarName(oldName))
        return fail(error, "`$name` is the node the instance's parent ticks: it keeps its name");
    if (!newName.empty() && newName[0] == '$')
        return fail(error, "a `$` name would be replaced by an argument: use `~x` or a plain name");
    if (!isValidNodeName(newName, true)) return fail(error, nameRule(newName));
    NameSet taken;
    addTemplateNames(t, taken);
    if (taken.count(std::string(newName)))
        return fail(error, "template " + q(t.name) + " already has a node " + q(newName));
    const RenameMap map{{std::string(oldName), std::string(newName)}};
    for (auto& n : nodes) {
        if (n.name == oldName) n.name = newName;
        renameRefsInNode(n, map);
    }
    setTemplateNodes(t, std::move(nodes));
    if (Value* vc = t.body.find("children")) renameValue(*vc, map, true);
    if (Value* vars = t.body.find("vars")) renameVariableKeys(*vars, map);
    if (Value* u = t.body.find("unpack"); u && u->isMap())
        for (auto& section : u->entries()) {
            if (Value* n = section.value.find("nodes"); n && n->isMap())
                for (auto& e : n->entries()) {
                    const Value* type = e.value.find("type");
                    const bool templated =
                        type && type->isScalar() &&
                        (type->text().rfind("t/", 0) == 0 || type->text().rfind("template/", 0) == 0);
                    renameRefsInBody(e.value, templated, map);
                }
            if (Value* vars = section.value.find("vars")) renameVariableKeys(*vars, map);
        }
    return true;
}

namespace {
// The first error `after` has beyond the number `before` has ("" when it has no more).
std::string newError(const Document& before, const Document& after) {
    const auto errorsOf = [](const Document& d) {
        std::vector<std::string> out;
        const std::unique_ptr<Build> b = buildFromDocument(d);
        for (const Diagnostic& g : b->diags.all())
            if (g.severity == Severity::Error) out.push_back(g.message);
        return out;
    };
    const std::vector<std::string> was = errorsOf(before), now = errorsOf(after);
    if (now.size() <= was.size()) return {};
    for (const std::string& m : now)
        if (std::find(was.begin(), was.end(), m) == was.end()) return m;
    return now.back();
}
} // namespace

bool renameInTemplate(Document& doc, std::string_view templateName, std::string_view oldName,
                      std::string_view newName, std::string* error) {
    auto it = std::find_if(doc.templates.begin(), doc.templates.end(),
                           [&](const TemplateDecl& t) { return t.name == templateName; });
    if (it == doc.templates.end()) return fail(error, "the document has no template " + q(templateName));
    Document work = doc;
    if (!renameInTemplate(work.templates[static_cast<std::size_t>(it - doc.templates.begin())], oldName,
                          newName, error))
        return false;
    const RenameMap made = memberRenames(doc, work, {});
    for (auto& n : work.nodes) renameRefsInNode(n, made);
    renameDocumentRefs(work, made);
    // What the instances make under the new name must fit the tree: a plain name made by two instances,
    // or one a node of the file already has, would break it.
    if (const std::string broken = newError(doc, work); !broken.empty())
        return fail(error, "the tree would break: " + broken);
    doc = std::move(work);
    return true;
}

namespace {
// Renames `type: t/old` (or template/old) in `v`, recursively.
void renameTemplateUses(Value& v, std::string_view oldName, const std::string& newName) {
    if (v.isList()) {
        for (auto& item : v.items()) renameTemplateUses(item, oldName, newName);
        return;
    }
    if (!v.isMap()) return;
    for (auto& e : v.entries()) {
        if (e.key == "type" && e.value.isScalar()) {
            const std::string& t = e.value.text();
            for (std::string_view prefix : {"t/", "template/"})
                if (t.size() == prefix.size() + oldName.size() && t.rfind(prefix, 0) == 0 &&
                    std::string_view(t).substr(prefix.size()) == oldName) {
                    e.value.setText(std::string(prefix) + newName);
                    break;
                }
        } else {
            renameTemplateUses(e.value, oldName, newName);
        }
    }
}
} // namespace

bool renameTemplate(Document& doc, std::string_view oldName, std::string_view newName, std::string* error) {
    auto it = std::find_if(doc.templates.begin(), doc.templates.end(),
                           [&](const TemplateDecl& t) { return t.name == oldName; });
    if (it == doc.templates.end()) {
        if (builtinTemplates().find(oldName))
            return fail(error, "template " + q(oldName) + " is built in: it cannot be renamed");
        return fail(error, "the document has no template " + q(oldName));
    }
    if (oldName == newName) return true;
    if (!isIdentifier(newName))
        return fail(error, q(newName) + " is not a valid template name (letters, digits, `_` and `.`)");
    if (doc.findTemplate(newName)) return fail(error, "a template named " + q(newName) + " already exists");
    if (builtinTemplates().find(newName))
        return fail(error, q(newName) + " is a built-in template: the renamed one would hide it");
    const std::string n(newName);
    it->name = n;
    for (auto& node : doc.nodes) {
        Value* type = node.body.find("type");
        if (!type || !type->isScalar()) continue;
        if (type->text() == "t/" + std::string(oldName)) type->setText("t/" + n);
        if (type->text() == "template/" + std::string(oldName)) type->setText("template/" + n);
    }
    for (auto& t : doc.templates) renameTemplateUses(t.body, oldName, n);
    return true;
}

// ---- Clipboard ------------------------------------------------------------------------------------

std::string subtreeToYaml(const NodeList& list, std::string_view name) {
    Index idx = indexOf(list);
    std::vector<std::string> names = subtreeOf(list, idx, name);
    if (names.empty()) return {};
    Value m = Value::map();
    for (const auto& n : names) m.entries().push_back({n, {}, list[idx.at(n)].body});
    return emitYaml(m);
}

bool pasteSubtree(NodeList& list, const Document& forNames, const std::string& yamlText,
                  std::string_view parent, int index, std::string* newRootName, std::string* error) {
    Diagnostics diags;
    std::optional<Value> top = readYaml(yamlText, "<clipboard>", diags);
    if (!top || diags.hasErrors()) {
        for (const auto& d : diags.all())
            if (d.severity == Severity::Error)
                return fail(error, "the pasted text is not valid YAML (line " + std::to_string(d.loc.line) +
                                       ", column " + std::to_string(d.loc.column) + ": " + d.message + ")");
        return fail(error, "the pasted text is not valid YAML");
    }
    if (top->isNull()) return fail(error, "there is nothing to paste");
    if (!top->isMap()) return fail(error, "the pasted text must be a map of nodes (`name: {type: ...}`)");
    std::vector<Value::Entry> entries = top->entries();
    if (const Value* nodes = top->find("nodes"); nodes && nodes->isMap() && !nodes->find("type"))
        entries = nodes->entries();
    if (entries.empty()) return fail(error, "there is nothing to paste");
    NodeList pasted;
    for (auto& e : entries) {
        const Value* type = e.value.find("type");
        if (!e.value.isMap() || !type || !type->isScalar() || type->text().empty())
            return fail(error, "the pasted node " + q(e.key) + " is not a map of fields with a `type`");
        if (!isValidNodeName(e.key, true)) return fail(error, "the pasted " + nameRule(e.key));
        pasted.push_back({e.key, e.keyLoc, e.value}); // its place in the pasted text: its comments follow it
    }
    Index pidx = indexOf(pasted);
    const bool inTemplate = findIn(list, "$name") != nullptr;
    NameSet hasPastedParent;
    for (const auto& n : pasted) {
        if (kindOf(n) == Kind::Control || kindOf(n) == Kind::Unknown)
            for (const auto& r : refsOf(n))
                if (!pidx.count(r.name) && !(inTemplate && r.name.size() > 1 && r.name[0] == '$'))
                    return fail(error, "the pasted node " + q(n.name) + " has the child " + q(r.name) +
                                           ", which is not pasted");
        for (const auto& c : childNames(n, pidx)) hasPastedParent.insert(c);
    }
    std::vector<std::string> roots;
    for (const auto& n : pasted)
        if (!hasPastedParent.count(n.name)) roots.push_back(n.name);
    if (roots.empty()) return fail(error, "the pasted nodes are all children of one another (a cycle)");
    if (!parent.empty() && !findIn(list, parent)) return fail(error, "there is no node named " + q(parent));

    // New names: what is taken in the document and the list, and every name given so far.
    NameSet taken = takenNames(forNames);
    for (const auto& n : list) taken.insert(n.name);
    // Names that stay are taken first, so that a new name never takes one of them.
    std::vector<std::string> bases;
    for (const auto& n : pasted) {
        std::string base = n.name;
        if (base[0] == '$') base = (inTemplate ? "~" : "") + base.substr(1);
        if (base[0] == '~' && !inTemplate) base = base.substr(1);
        bases.push_back(base == n.name && !taken.count(base) ? std::string() : base);
    }
    for (std::size_t i = 0; i < pasted.size(); ++i)
        if (bases[i].empty()) taken.insert(pasted[i].name);
    RenameMap map;
    for (std::size_t i = 0; i < pasted.size(); ++i) {
        if (bases[i].empty()) continue;
        std::string fresh = nextFree(bases[i], [&](const std::string& s) { return taken.count(s) > 0; });
        taken.insert(fresh);
        map.emplace(pasted[i].name, fresh);
    }
    for (auto& n : pasted) {
        if (auto it = map.find(n.name); it != map.end()) n.name = it->second;
        renameRefsInNode(n, map);
    }
    NameSet rootSet;
    for (auto& r : roots) {
        if (auto it = map.find(r); it != map.end()) r = it->second;
        rootSet.insert(r);
    }
    for (auto& n : pasted)
        if (rootSet.count(n.name)) updateParentField(n, parent);
    return atomically(list, [&](NodeList& work) {
        if (!parent.empty()) {
            NodeDecl* p = findIn(work, parent);
            for (std::size_t k = 0; k < roots.size(); ++k)
                if (!insertRef(*p, roots[k], index < 0 ? -1 : index + static_cast<int>(k), error))
                    return false;
        }
        std::size_t at = std::min(declarationSlot(work, parent), work.size());
        work.insert(work.begin() + static_cast<std::ptrdiff_t>(at), pasted.begin(), pasted.end());
        if (newRootName) *newRootName = roots.front();
        return true;
    });
}

// ---- Templates from subtrees, and back ------------------------------------------------------------

bool makeTemplate(Document& doc, const MakeTemplateSpec& spec, std::string* error) {
    const std::string& tname = spec.templateName;
    if (!isIdentifier(tname))
        return fail(error, q(tname) + " is not a valid template name (letters, digits, `_` and `.`)");
    if (doc.findTemplate(tname)) return fail(error, "a template named " + q(tname) + " already exists");
    if (builtinTemplates().find(tname))
        return fail(error, q(tname) + " is a built-in template: the new one would hide it");
    Index idx = indexOf(doc.nodes);
    auto rootIt = idx.find(spec.root);
    if (rootIt == idx.end()) return fail(error, "there is no node named " + q(spec.root));
    const NodeDecl& rootDecl = doc.nodes[rootIt->second];
    if (kindOf(rootDecl) != Kind::Control && kindOf(rootDecl) != Kind::Leaf)
        return fail(error,
                    "the root of a new template must be a primary node, and " + q(spec.root) + " is not");
    const std::vector<std::string> all = subtreeOf(doc.nodes, idx, spec.root);
    const NameSet inSubtree(all.begin(), all.end());

    // Arguments.
    NameSet argNames;
    auto checkArg = [&](const std::string& a) {
        if (!isArgName(a)) return fail(error, "the argument name " + q(a) + " is not an identifier");
        if (isReservedArg(a))
            return fail(error, q(a) + " cannot be an argument name: it is a field of every node");
        if (!argNames.insert(a).second) return fail(error, "the argument " + q(a) + " is given twice");
        return true;
    };
    NameSet kept; // node arguments and their subtrees: they stay in the document
    RenameMap toTemplate{{spec.root, "$name"}};
    for (const auto& [node, arg] : spec.nodeArgs) {
        if (!inSubtree.count(node)) return fail(error, q(node) + " is not in the subtree of " + q(spec.root));
        if (node == spec.root) return fail(error, "the root " + q(node) + " cannot be a node argument");
        if (kept.count(node)) return fail(error, q(node) + " is already inside another node argument");
        if (!checkArg(arg)) return false;
        for (const auto& k : subtreeOf(doc.nodes, idx, node)) {
            if (toTemplate.count(k))
                return fail(error, "the node argument " + q(k) + " is inside another one");
            kept.insert(k);
        }
        toTemplate.emplace(node, "$" + arg);
    }
    std::vector<std::string> moved;
    for (const auto& n : all)
        if (!kept.count(n)) moved.push_back(n);
    const NameSet movedSet(moved.begin(), moved.end());
    std::vector<std::pair<const MakeTemplateSpec::ValueArg*, Value>> valueArgs;
    for (const auto& va : spec.valueArgs) {
        if (!movedSet.count(va.node))
            return fail(error, q(va.node) +
                                   " is not a node that moves into the template (the value argument " +
                                   q(va.arg) + ")");
        if (va.field == "type" || va.field == "children" || va.field == "parent" || isViewField(va.field))
            return fail(error, "the field " + q(va.field) + " cannot become an argument");
        const Value* v = doc.nodes[idx.at(va.node)].body.find(va.field);
        if (!v) return fail(error, q(va.node) + " has no field " + q(va.field));
        if (v->isMap() || v->isNull() ||
            (v->isList() &&
             std::any_of(v->items().begin(), v->items().end(), [](const Value& i) { return !i.isScalar(); })))
            return fail(error, "the field " + q(va.field) + " of " + q(va.node) +
                                   " is not a text or a list of texts, so it cannot be an argument");
        for (const auto& other : valueArgs)
            if (other.first->node == va.node && other.first->field == va.field)
                return fail(error,
                            "the field " + q(va.field) + " of " + q(va.node) + " is made an argument twice");
        if (!checkArg(va.arg)) return false;
        valueArgs.emplace_back(&va, *v);
    }

    // Moved nodes: names that the expansion will make, and text that substitution would change.
    NameSet taken = takenNames(doc);
    for (const auto& m : moved) taken.erase(m);
    RenameMap toExpanded; // outside references to moved nodes
    for (const auto& m : moved) {
        if (!isIdentifier(m))
            return fail(error, "the node " + q(m) + " cannot move into a template: " + nameRule(m));
        if (m == spec.root) continue;
        toTemplate.emplace(m, "~" + m);
        std::string expanded = "_" + spec.root + "_" + m;
        if (taken.count(expanded))
            return fail(error, "the node " + q(m) + " would be made as " + q(expanded) +
                                   " by the new template, and that name is already used");
        toExpanded.emplace(m, expanded);
    }
    auto isValueArg = [&](const std::string& node, const std::string& field) {
        return std::any_of(valueArgs.begin(), valueArgs.end(),
                           [&](const auto& v) { return v.first->node == node && v.first->field == field; });
    };
    std::function<bool(const Value&)> holdsSubstitutable = [&](const Value& v) {
        if (v.isScalar()) return substitutable(v.text());
        for (const auto& i : v.items())
            if (holdsSubstitutable(i)) return true;
        for (const auto& e : v.entries())
            if (substitutable(e.key) || holdsSubstitutable(e.value)) return true;
        return false;
    };
    for (const auto& m : moved)
        for (const auto& e : doc.nodes[idx.at(m)].body.entries())
            if (!isValueArg(m, e.key) && (substitutable(e.key) || holdsSubstitutable(e.value)))
                return fail(error, "the field " + q(e.key) + " of " + q(m) +
                                       " holds `$` or `~x`, which the template would substitute");

    // The template.
    Value nodes = Value::map();
    Value instance = Value::map();
    instance.set("type", Value::scalar("t/" + tname));
    for (const auto& m : moved) {
        NodeDecl n = doc.nodes[idx.at(m)];
        for (const auto& [va, value] : valueArgs)
            if (va->node == m) n.body.set(va->field, Value::scalar("$" + va->arg));
        if (m == spec.root) {
            std::vector<Value::Entry> rest;
            for (auto& e : n.body.entries()) {
                if (e.key != "type" && isViewField(e.key))
                    instance.entries().push_back(e);
                else
                    rest.push_back(std::move(e));
            }
            n.body.entries() = std::move(rest);
        }
        renameRefsInNode(n, toTemplate);
        nodes.entries().push_back({toTemplate.at(m), {}, std::move(n.body)});
    }
    Value body = Value::map();
    if (!argNames.empty()) {
        Value required = Value::list();
        for (const auto& [node, arg] : spec.nodeArgs) required.push(Value::scalar(arg));
        for (const auto& [va, value] : valueArgs) required.push(Value::scalar(va->arg));
        Value args = Value::map();
        args.set("required", std::move(required));
        body.set("args", std::move(args));
    }
    body.set("nodes", std::move(nodes));
    if (!spec.nodeArgs.empty()) {
        Value children = Value::list();
        for (const auto& [node, arg] : spec.nodeArgs) children.push(Value::scalar("$" + arg));
        body.set("children", std::move(children));
    }
    for (const auto& [node, arg] : spec.nodeArgs) instance.set(arg, Value::scalar(node));
    for (const auto& [va, value] : valueArgs) {
        Value passed = value;
        renameValue(passed, toExpanded, true);
        instance.set(va->arg, std::move(passed));
    }

    const int errorsBefore = buildErrorCount(doc, nullptr);
    return atomically(doc, [&](Document& work) {
        work.nodes[idx.at(spec.root)].body = instance;
        std::erase_if(work.nodes,
                      [&](const NodeDecl& n) { return n.name != spec.root && movedSet.count(n.name) > 0; });
        for (auto& n : work.nodes)
            if (n.name != spec.root) renameRefsInNode(n, toExpanded);
        renameDocumentRefs(work, toExpanded);
        TemplateDecl t;
        t.name = tname;
        t.body = body;
        work.templates.push_back(std::move(t));
        // A file's first template goes before its nodes.
        auto& order = work.sectionOrder;
        if (std::find(order.begin(), order.end(), "templates") == order.end())
            order.insert(std::find(order.begin(), order.end(), "nodes"), "templates");
        // Names that templated nodes of the subtree made are now made one level deeper.
        const RenameMap made = memberRenames(doc, work, toExpanded);
        for (auto& n : work.nodes)
            if (n.name != spec.root) renameRefsInNode(n, made);
        renameDocumentRefs(work, made);
        // Inside the template such a name is written with `~` for the instance's prefix `_<root>_`.
        RenameMap madeInside;
        const std::string prefix = "_" + spec.root + "_";
        for (const auto& [from, to] : made) {
            const std::size_t at = to.find(prefix);
            if (at == std::string::npos || at + prefix.size() >= to.size() ||
                !isSubstChar(to[at + prefix.size()]))
                continue;
            std::string form = to;
            form.replace(at, prefix.size(), "~");
            madeInside.emplace(from, form);
        }
        TemplateDecl& added = work.templates.back();
        NodeList inside = templateNodes(added);
        for (auto& n : inside) renameRefsInNode(n, madeInside);
        setTemplateNodes(added, std::move(inside));
        std::string first;
        if (buildErrorCount(work, &first) > errorsBefore)
            return fail(error, "the document would not build with the new template: " + first);
        return true;
    });
}

bool inlineInstance(Document& doc, std::string_view name, std::string* error) {
    const std::ptrdiff_t at = positionOf(doc.nodes, name);
    if (at < 0) return fail(error, "there is no node named " + q(name));
    const NodeDecl& inst = doc.nodes[static_cast<std::size_t>(at)];
    if (!inst.isTemplated()) return fail(error, q(name) + " is not a templated node");
    Diagnostics libDiags;
    Library lib = buildLibrary(doc, libDiags);
    const TemplateDecl* t = lib.templates.find(inst.templateName());
    if (!t) return fail(error, "unknown template " + q(inst.templateName()) + " for node " + q(name));
    Diagnostics diags;
    InstanceExpansion ex;
    if (!expandInstanceOnce(inst.name, inst.loc, inst.body, *t, diags, ex) || diags.hasErrors())
        return fail(error, "cannot inline " + q(name) + ": " + firstError(diags));
    Index idx = indexOf(doc.nodes);
    NameSet made;
    NodeList generated;
    for (const auto& e : ex.nodes) {
        if (!e.value.isMap())
            return fail(error,
                        "the node " + q(e.key) + " of template " + q(t->name) + " is not a map of fields");
        if (!made.insert(e.key).second)
            return fail(error, "the template " + q(t->name) + " makes the node " + q(e.key) + " twice");
        if (e.key != name && idx.count(e.key))
            return fail(error,
                        "inlining " + q(name) + " makes the node " + q(e.key) + ", which already exists");
        generated.push_back({e.key, {}, e.value});
    }
    if (!doc.vars.isNull() && !doc.vars.isMap() && !ex.vars.empty())
        return fail(error, "the document's `vars` is not a map, so the template's variables cannot join it");
    return atomically(doc, [&](Document& work) {
        work.nodes.erase(work.nodes.begin() + at);
        work.nodes.insert(work.nodes.begin() + at, generated.begin(), generated.end());
        // The variables' initial values as they were: imported, then the document's, then the template's.
        std::unordered_map<std::string, std::string> initial;
        for (const auto& v : lib.importedVariables) initial[v.name] = v.initial;
        Diagnostics ignored;
        for (const auto& v : declaredVariables(doc, ignored)) initial[v.name] = v.initial;
        for (const auto& v : ex.vars) {
            auto it = initial.find(v.key);
            if (it != initial.end() && it->second == v.value.text()) continue;
            if (work.vars.isNull()) work.vars = Value::map();
            work.vars.set(v.key, v.value);
            initial[v.key] = v.value.text();
        }
        return true;
    });
}

} // namespace tp
