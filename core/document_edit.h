// The editor's structured editing operations, as pure functions on the document model.
//
// The GUI calls one on a copy of the document, saves it with saveDocument() and pushes an undo command.
// Every operation either succeeds, leaving the document consistent (names unique, every `children` item
// and root designator names a node, `parent:` fields match the tree), or returns false with a one-sentence
// message in `*error` (when `error` is not null) and leaves its arguments exactly as they were.
//
// A node collection (NodeList) is the document's `nodes` or a template's `nodes:` map (see templateNodes);
// the list operations work on both. A node's *children* are:
//   - control node (sequence, selector, skipper, parallel): the items of its `children` list;
//   - templated node (t/NAME): the values of its arguments (scalars or list items, view fields excepted)
//     that name a node of the same collection: `child: c`, `children: [a, b]` (the template is not needed);
//   - action, condition: none.
// Queries see only nodes declared in the collection (a template's `$child` is not one of its nodes).
//
// The root of a collection is a node without parent. In a template collection the node `$name` is its
// root: it is never deleted, moved under another node, given a parent or renamed. The document's root is
// also named by `common.root_child`, a `parent: ""` field or `root:` (SPEC §5): the Document overloads of
// insertParent, deleteSubtree, deleteKeepChildren and moveNode keep those designators right; the
// NodeList versions are for template collections (they also update `parent:` fields, `parent: ""` of
// the root included, since these are fields of the nodes).
//
// New declarations are placed right after the last declaration of their parent's subtree (at the end
// for a top-level node), so that a saved file keeps reading top-down.
#pragma once

#include "document.h"
#include "tree.h"

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace tp {

using NodeList = std::vector<NodeDecl>;

// ---- Template collections -------------------------------------------------------------------------

// The template's `nodes:` map as a NodeList (in order; an entry that is not a map is kept as it is).
NodeList templateNodes(const TemplateDecl& t);
// Writes `nodes` back as the template's `nodes:` map, in place (other keys and their order are kept).
void setTemplateNodes(TemplateDecl& t, NodeList nodes);

// ---- Names and queries ----------------------------------------------------------------------------

// A name the operations accept for a node: an identifier [A-Za-z_][A-Za-z0-9_.]* (what `__STATE__NAME`
// can refer to) and, with `inTemplate`, also `~x` (x made of [A-Za-z0-9_.], first not `.`) and `$name`.
// The NodeList operations accept every template form (they cannot tell a document from a template);
// renameNode (the document's) accepts identifiers only.
bool isValidNodeName(std::string_view name, bool inTemplate);

// `base` if free, else base_2, base_3, ... (a base that already ends in _N continues from N + 1).
// Free in a document: no node of the document, no node of any of its templates (as written: `~x`,
// `$name`, plain names) and no node its expansion makes (`_inst_x`, with the built-in and own templates).
std::string uniqueName(const Document& doc, std::string_view base);
// The same with the document's expansion already at hand (the editor's tree): no expanding again.
std::string uniqueName(const Document& doc, const Tree& expanded, std::string_view base);
// Free in a collection: not declared in `list`.
std::string uniqueName(const NodeList& list, std::string_view base);

// The first node (in declaration order) that has `name` as a child; "" if none or `name` is not declared.
std::string parentOf(const NodeList& list, std::string_view name);
// The children of `name` that are declared in `list`, in order.
std::vector<std::string> childrenOf(const NodeList& list, std::string_view name);
// `name` and everything below it, preorder, declared nodes only (each once, even in a broken cycle);
// empty if `name` is not declared.
std::vector<std::string> subtree(const NodeList& list, std::string_view name);
// The document's root as the expander chooses it (common.root_child, `parent: ""`, `root:`, the only
// node without parent); "" if there is none or it is ambiguous.
std::string rootOf(const Document& doc);

// ---- Adding and restructuring ---------------------------------------------------------------------

// A node of a primary type with the fields that make it valid: action `assign: {}` (does nothing, S),
// condition `S: default` (always S), control node `children: []`. A templated type (t/NAME) gets no
// fields: its arguments are the caller's.
NodeDecl newNode(std::string name, std::string type);

// Adds `node` under `parent` at child position `index` (-1 = last; "" = a top-level node, index
// ignored). Missing default fields are filled in as by newNode.
// Decision on an "empty" control node: a new control node starts with `children: []`. The document stays
// consistent (nothing dangles) and validation reports "has no children" until a child is added; to make
// a control node that is valid at once, use insertParent. A new node therefore has no children: a
// non-empty `children`, or a templated node's argument naming an existing node, is refused (that is
// insertParent's job). The parent must be a control node, or a templated node with a `children` list
// argument. If the parent has a `parent:` field (ABTM-2 style), the new node gets one too; a `parent:`
// field the new node comes with is set to its parent (removed for a top-level node).
bool addNode(NodeList& list, NodeDecl node, std::string_view parent, int index = -1,
             std::string* error = nullptr);

// `newParent` (a new control node, or a templated node whose arguments name `node`, e.g.
// {type: t/latch, child: node}) takes `node`'s place among its parent's children, in whatever slot that
// is, and has `node` as its only child (a control node's `children` must be absent or empty: it becomes
// [node]). `node` may be top-level: `newParent` is then top-level (and, in the Document version, the new
// root if `node` was the root).
bool insertParent(NodeList& list, std::string_view node, NodeDecl newParent, std::string* error = nullptr);
bool insertParent(Document& doc, std::string_view node, NodeDecl newParent, std::string* error = nullptr);

// Deletes `name` and its subtree, and every `children` item naming a deleted node. Refused when `name`
// is a scalar argument of a templated node (`child: name`: replace or delete the templated node instead).
// Expressions reading `__STATE__` of a deleted node are left as written (validation warns).
// Document version: deleting the root removes `root:` / `common.root_child`.
bool deleteSubtree(NodeList& list, std::string_view name, std::string* error = nullptr);
bool deleteSubtree(Document& doc, std::string_view name, std::string* error = nullptr);

// Deletes `name` only: its children take its place in its parent's children, in order. A top-level node
// may have at most one child, which becomes top-level; the document's root (Document version) exactly
// one, which becomes the root. In a scalar slot (`child: name`) it needs exactly one child.
bool deleteKeepChildren(NodeList& list, std::string_view name, std::string* error = nullptr);
bool deleteKeepChildren(Document& doc, std::string_view name, std::string* error = nullptr);

// Moves `name` (with its subtree) under `newParent` at child position `index` (-1 = last; the position
// it will have, also when it stays under the same parent). `newParent` "" makes it a top-level, unattached
// node. Refused under itself or its own descendants, and out of a scalar slot (`child: name`).
// Document version: moving the root under an unattached node makes that node's top the root.
bool moveNode(NodeList& list, std::string_view name, std::string_view newParent, int index = -1,
              std::string* error = nullptr);
bool moveNode(Document& doc, std::string_view name, std::string_view newParent, int index = -1,
              std::string* error = nullptr);

// Moves `name` by `delta` places among its siblings (Alt+Up = -1, Alt+Down = +1); refused past either end
// and for a node without siblings list (top-level, or a scalar argument of a templated node).
bool moveAmongSiblings(NodeList& list, std::string_view name, int delta, std::string* error = nullptr);

// ---- Fields ---------------------------------------------------------------------------------------

// Changes a control node's type among sequence, selector, skipper, parallel (and their aliases fallback,
// rssequence); its children are kept. Anything else is refused.
bool changeType(NodeList& list, std::string_view name, std::string_view type, std::string* error = nullptr);
// Sets (keeping its place) or adds a field: S/F/R, expr, true_state, assign, template arguments, view
// fields. `type`, `children` and `parent` are refused: the operations above keep them consistent. A
// templated node's argument is a text or a list of texts; one that names a node which already has
// another parent, or an ancestor of the node, is refused.
bool setField(NodeList& list, std::string_view name, std::string_view key, Value value,
              std::string* error = nullptr);
// Removes a field (not `type`, `children` or `parent`); a node that an argument named becomes top-level.
bool removeField(NodeList& list, std::string_view name, std::string_view key, std::string* error = nullptr);
// Rewrites a condition in the other style, deciding the same in every tick: ABTM-2's `expr`,
// `true_state` (S when absent), `false_state` (R when absent) becomes `<true>: expr` and
// `<false>: default` (one `<state>: default` when both are the same); S/F/R becomes `expr`, `true_state`
// and `false_state`, which is refused when more than one of S, F, R has an expression (the expr style
// has one). Other fields stay.
bool switchConditionStyle(NodeList& list, std::string_view name, std::string* error = nullptr);

// ---- Renaming -------------------------------------------------------------------------------------

// Renames a node of the document and every reference to it: children lists, `root:`,
// `common.root_child`, `parent:` fields, templated nodes' argument values that are exactly the name (a
// scalar or a list item), every `__STATE__old` in any scalar or key of any node (only as a whole
// identifier: `__STATE__old2` and `__STATE__old.x` are other names), sample keys and `vars`/`set`/
// `variables` names `__STATE__old`. When the expansion names nodes after it (`_old_mask` of an instance
// `old`), references to those follow too. Templates are not changed. The new name must be an identifier
// that uniqueName(doc, ...) would accept.
bool renameNode(Document& doc, std::string_view oldName, std::string_view newName,
                std::string* error = nullptr);
// The same with the document's expansion at hand (the editor's tree): the names it makes are not expanded
// again.
bool renameNode(Document& doc, const Tree& expanded, std::string_view oldName, std::string_view newName,
                std::string* error = nullptr);
// The same inside a template: names are `~x` or plain identifiers (`$name` is never renamed, and nothing
// is renamed to a `$` name), references are children lists (the collection's, the template's view
// `children` and `unpack` sections'), arguments of its templated nodes, and `__STATE__~x` identifiers.
bool renameInTemplate(TemplateDecl& t, std::string_view oldName, std::string_view newName,
                      std::string* error = nullptr);
// The same for template `templateName` of the document; the document's references to the names its
// instances make from the old one (`__STATE___inst_old` for `~old`) follow.
bool renameInTemplate(Document& doc, std::string_view templateName, std::string_view oldName,
                      std::string_view newName, std::string* error = nullptr);
// Renames a template of the document, and every `type: t/old` / `template/old` in the document's nodes
// and in every template (`unpack` sections included). The name of a built-in template is refused.
bool renameTemplate(Document& doc, std::string_view oldName, std::string_view newName,
                    std::string* error = nullptr);

// ---- Clipboard ------------------------------------------------------------------------------------

// The declarations of `name`'s subtree, root first (preorder), as a YAML block map `name: {...}` then its
// descendants, in the project's deterministic style: paste it under `nodes:` in a text editor, or into
// pasteSubtree. "" if `name` is not declared.
std::string subtreeToYaml(const NodeList& list, std::string_view name);

// Pastes node declarations (subtreeToYaml's text, any `name: {type: ...}` map, or a document with a
// `nodes:` section): every pasted name that is taken (in `list`, or as uniqueName(forNames, ...) sees it)
// gets uniqueName's next free one, and the children lists, templated arguments, `parent:` fields and
// `__STATE__` references among the pasted nodes follow. The pasted roots (pasted nodes no pasted node has
// as a child, usually one) are attached under `parent` at `index`, `index + 1`, ... (-1 = last; ""
// = top-level). A `$x` name pasted is always renamed (`~x` in a template collection, one with a `$name`
// node; `x` in a document), as is a `~x` name pasted into a document (`x`). `*newRootName` (when not null)
// gets the first root's final name. Refused: text that is not YAML (the parser's message), a pasted node
// without `type`, a `children` item naming a node that is not pasted. `forNames` may be the document
// whose `nodes` is `list`. In a template collection a `children` item may also be an argument (`$child`).
bool pasteSubtree(NodeList& list, const Document& forNames, const std::string& yamlText,
                  std::string_view parent, int index, std::string* newRootName = nullptr,
                  std::string* error = nullptr);

// ---- Templates from subtrees, and back ------------------------------------------------------------

struct MakeTemplateSpec {
    std::string templateName;
    std::string root; // the subtree that becomes the template (a primary node of the document)
    // Nodes of the subtree that become node arguments: {node, argument}, e.g. {"c", "child"}. Each stays in
    // the document with its own subtree; the instance passes it (`child: c`) and the template's view
    // `children` lists them, in this order.
    std::vector<std::pair<std::string, std::string>> nodeArgs;
    // Fields of moved nodes whose value becomes `$argument` in the template; the instance passes the value.
    struct ValueArg {
        std::string node, field, arg;
    };
    std::vector<ValueArg> valueArgs;
};

// Turns a subtree into a new template of the document and one instance of it. In the template the root
// becomes `$name`, the other moved nodes `~x`, the node arguments `$arg`, in children lists, arguments,
// `parent:` fields and `__STATE__` references. The subtree is replaced, at its place, by the templated
// node {type: t/NAME, view fields of the old root, node arguments, value arguments} named like the old
// root; all arguments are required. A moved node `x` is now made by the expansion as `_<root>_x` (and the
// nodes a moved templated node makes, one level deeper): the references to them outside the subtree
// (expressions, samples, vars, `parent:`) are renamed to that, so the document runs exactly as before.
// Refused: a name clash, an argument name that is not an identifier or is reserved, a moved node whose text
// holds `$` or `~x` (the template would substitute it), and any result that builds with more errors than the
// document had.
bool makeTemplate(Document& doc, const MakeTemplateSpec& spec, std::string* error = nullptr);

// Replaces the templated node `name` of the document by its expansion one level deep, exactly as the
// expander makes it (core/expander.h expandInstanceOnce): `$name` -> name, `~x` -> `_name_x`, arguments,
// optional defaults, list arguments, `construct` and `unpack`; nested templated nodes stay templated with
// their substituted arguments. The template's variables join the document's `vars` unless the document
// already starts them at the same value (a template's `vars` came last, so its value is the one that held).
// Templates come from the built-in library, the document's imports and its own templates.
bool inlineInstance(Document& doc, std::string_view name, std::string* error = nullptr);

} // namespace tp
