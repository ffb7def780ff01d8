// The expanded tree: primary nodes only (what runs), plus for every templated node its instance record
// (template, arguments as written, members, view children) for the hidden and expanded views.
#pragma once

#include "name_index.h"
#include "node_type.h"
#include "source_loc.h"
#include "value.h"

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace tp {

struct TreeNode {
    std::string name;
    SourceLoc loc; // of the name (inside the template for template members)
    Value fields;  // the node's fields after substitution (type, children, S/F/R, assign, ...)
    std::vector<int> children;
    int parent = -1;
    int instance = -1; // innermost templated node that generated it, -1 for a node of the file
    NodeType type = NodeType::Sequence; // (the small members last: 152 bytes, not 160)
    bool hide = false;                  // `hide:` view field: starts collapsed
};

struct TemplateInstance {
    std::string name; // the templated node's name (= the name of its `$name` node)
    std::string templateName;
    SourceLoc loc;
    Value args;                      // the templated node's fields as written, without `type`
    Value viewArgs;                  // what its hidden view shows: its `$name` node's `view:` map, else
                                     // `args` without `view_exclude` and the fields of every node
    int parentInstance = -1;         // the instance whose template wrote this one, -1 for the file's
    int rootNode = -1;               // the `$name` node (what the parent ticks)
    std::vector<int> members;        // every primary node it generated, nested instances' included
    std::vector<int> viewChildren;   // nodes shown as its children when hidden
    std::vector<int> childInstances; // instances nested directly in it
};

// A declared variable with its initial value and the ABTM-1 scope it was declared in ("" if none).
struct VariableDecl {
    std::string name;
    std::string initial; // as written ("" = 0)
    SourceLoc loc;
    std::string scope; // input, output, pure_output, output_no_send_zero, or ""
};

// A child named in a `children` list that could not be made: not declared, or its declaration failed (an
// unknown type or template, bad arguments). The tree leaves it out; the GUI draws it, marked, where it
// would be, so that a broken tree keeps its shape.
struct BrokenChild {
    int parent = -1;  // the node whose `children` names it
    int position = 0; // how many of the parent's (good) children come before it
    std::string name;
    SourceLoc loc;       // of the name in the `children` list
    std::string problem; // the error that left it out
};

struct Tree {
    std::vector<TreeNode> nodes;
    std::vector<BrokenChild> broken;
    std::vector<TemplateInstance> instances;
    std::vector<VariableDecl> variables; // file, imports and template `vars`, in declaration order
    Value samples;                       // list of {variable: value}
    int root = -1;
    NameIndex byName; // primary node name -> index into nodes
    std::unordered_map<std::string, int> instanceByName;

    int find(std::string_view name) const {
        return static_cast<int>(
            byName.find(name, [this](std::size_t k) -> const std::string& { return nodes[k].name; }));
    }
    // nodes.back() was just added: it can be found by its name.
    void indexLastNode() {
        byName.add(static_cast<std::uint32_t>(nodes.size() - 1),
                   [this](std::size_t k) -> const std::string& { return nodes[k].name; });
    }
    // The instances whose `$name` node is `node`, outermost first.
    std::vector<int> instancesRootedAt(int node) const;
};

} // namespace tp
