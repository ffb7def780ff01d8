#include "memory_choice.h"

#include "js_scan.h"

#include <cctype>

namespace tp {

namespace {

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

std::string where(const SourceLoc& l) {
    if (!l.known()) return {};
    return " (" + l.fileName() + ":" + std::to_string(l.line) + ":" + std::to_string(l.column) + ")";
}

struct Found {
    SyntaxHint hint;
    SourceLoc loc;
};

// The first expression of the tree with a hint of each strength.
void scanExpressions(const Document& doc, const Tree& tree, Found& jsOnly, Found& numericOnly,
                     Found& shared) {
    auto look = [&](const Value& v, bool condition) {
        if (!v.isScalar()) return;
        SyntaxHint h = syntaxHint(v.text(), condition);
        Found* slot = h.kind == SyntaxHint::JsOnly        ? &jsOnly
                      : h.kind == SyntaxHint::NumericOnly ? &numericOnly
                      : h.kind == SyntaxHint::Shared      ? &shared
                                                          : nullptr;
        if (slot && slot->hint.kind == SyntaxHint::None) *slot = {h, v.locate(h.offset)};
    };
    auto node = [&](const Value& fields, bool condition) {
        for (const char* key : {"expr", "S", "F", "R"})
            if (const Value* v = fields.find(key)) look(*v, condition);
        if (const Value* a = fields.find("assign"); a && a->isMap())
            for (const auto& e : a->entries()) look(e.value, false);
    };
    for (const TreeNode& n : tree.nodes) {
        // The built-in templates are written for the numeric grammar and run on either memory.
        if (fromBuiltinTemplate(n.loc)) continue;
        if (n.type == NodeType::Condition || n.type == NodeType::Action)
            node(n.fields, n.type == NodeType::Condition);
    }
    if (!tree.nodes.empty()) return;
    // A template library has no tree: its templates' nodes say what it was written for.
    for (const TemplateDecl& t : doc.templates)
        if (const Value* nodes = t.body.find("nodes"); nodes && nodes->isMap())
            for (const auto& e : nodes->entries())
                if (const Value* type = e.value.isMap() ? e.value.find("type") : nullptr;
                    type && type->isScalar())
                    if (type->text() == "condition" || type->text() == "action")
                        node(e.value, type->text() == "condition");
}

} // namespace

bool fromBuiltinTemplate(const SourceLoc& loc) {
    return loc.file && loc.file->rfind("<built-in>/", 0) == 0;
}

std::optional<MemoryKind> parseMemoryKind(std::string_view text) {
    const std::string t = lower(text);
    if (t == "javascript" || t == "js") return MemoryKind::JavaScript;
    if (t == "numeric") return MemoryKind::Numeric;
    return std::nullopt;
}

const char* memoryKindName(MemoryKind k) {
    return k == MemoryKind::JavaScript ? "JavaScript" : "numeric";
}

MemoryChoice chooseMemory(const Document& doc, const SourceLoc& memoryImport, const Tree& tree,
                          std::optional<MemoryKind> forced) {
    if (forced) return {*forced, "chosen on the command line (--memory)", {}};
    if (doc.memory.isScalar())
        if (std::optional<MemoryKind> k = parseMemoryKind(doc.memory.text()))
            return {*k, "the document's `memory: " + doc.memory.text() + "`", doc.memory.loc};
    if (memoryImport.known())
        return {MemoryKind::JavaScript, "`import.memory` (ABTM-2's JavaScript memory)", memoryImport};
    Found jsOnly, numericOnly, shared;
    scanExpressions(doc, tree, jsOnly, numericOnly, shared);
    // Syntax the numeric grammar cannot read decides; `==`, `!=`, `&&`, `||` (which both read) decide only
    // when nothing in the document is written for the calculator (`:=`, `=` comparing, `&`, `|`).
    if (jsOnly.hint.kind != SyntaxHint::None)
        return {MemoryKind::JavaScript,
                "`" + jsOnly.hint.what + "` in an expression reads only as JavaScript", jsOnly.loc};
    if (numericOnly.hint.kind != SyntaxHint::None)
        return {MemoryKind::Numeric,
                "`" + numericOnly.hint.what + "` in an expression is written for the numeric calculator",
                numericOnly.loc};
    if (shared.hint.kind != SyntaxHint::None)
        return {MemoryKind::JavaScript, "`" + shared.hint.what + "` in an expression is JavaScript",
                shared.loc};
    return {MemoryKind::Numeric, "no expression needs JavaScript", {}};
}

std::string describeMemory(const MemoryChoice& c) {
    return std::string("runs on ") + memoryKindName(c.kind) + " memory: " + c.reason + where(c.loc);
}

} // namespace tp
