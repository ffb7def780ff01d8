// The document model of one tree or template-library file, as written (before expansion). Every element
// keeps its source location. It is what the editor edits and what the writer saves.
#pragma once

#include "value.h"

#include <string>
#include <vector>

namespace tp {

// A node as declared under `nodes:` (or inside a template): its name and its fields (a map:
// `type`, `children`, per-type fields, template arguments, view fields).
struct NodeDecl {
    std::string name;
    SourceLoc loc; // of the name
    Value body;    // a map

    std::string type() const;                  // "" when missing
    std::vector<std::string> children() const; // scalar items of `children`
    bool isTemplated() const;                  // type is t/NAME or template/NAME
    std::string templateName() const;          // NAME of t/NAME ("" otherwise)
    bool operator==(const NodeDecl& o) const { return name == o.name && body == o.body; }
};

// A node template as declared under `templates:`: `args`, `nodes`, `children`, `vars`, `unpack`, ...
struct TemplateDecl {
    std::string name;
    SourceLoc loc;
    Value body;          // a map
    std::string comment; // what the template does (a leading `# ...` comment block, built-ins only)
    bool builtin = false;
    bool operator==(const TemplateDecl& o) const { return name == o.name && body == o.body; }
};

struct Document {
    std::string path;

    // Sections, each Null when absent. Kept as written so that saving loses nothing.
    Value imports;   // `import:` a list of paths, or ABTM-2 {yaml: [...], memory: {...}}
    Value common;    // ABTM-1 `common:` (root_child, parameters)
    Value root;      // top-level `root: NAME`
    Value variables; // ABTM-1 scopes {input: [..], output: [..], ...}
    Value set;       // ABTM-1 initial values
    Value vars;      // ABTM-2 {name: initial}
    Value ros;       // ABTM-2 {/topic: {type: subscriber|publisher|simple_action_client, var: NAME, ...}}
    Value memory;    // `memory: javascript` or `memory: numeric`: which memory the tree runs on (SPEC §9)
    std::vector<TemplateDecl> templates;
    std::vector<NodeDecl> nodes;
    Value samples;                         // list of {variable: value}
    std::vector<Value::Entry> extra;       // other top-level keys, preserved on save
    std::vector<std::string> sectionOrder; // top-level keys in the order they were read
    // Where each top-level key and its value were written (for patching the text, core/text_patch);
    // not part of the document's meaning: operator== ignores it, edits leave it as read.
    struct SectionPlace {
        std::string key;
        SourceLoc keyLoc, valueLoc;
    };
    std::vector<SectionPlace> sectionPlaces;

    bool hasNodes = false; // a `nodes:` section is present (a template library may have none)

    const NodeDecl* findNode(std::string_view name) const;
    const TemplateDecl* findTemplate(std::string_view name) const;
    // Structural equality (locations and path ignored).
    bool operator==(const Document& o) const;
};

} // namespace tp
