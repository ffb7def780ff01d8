#include "document.h"

namespace tp {

std::string NodeDecl::type() const {
    const Value* t = body.find("type");
    return t && t->isScalar() ? t->text() : std::string();
}

std::vector<std::string> NodeDecl::children() const {
    std::vector<std::string> out;
    if (const Value* c = body.find("children"); c && c->isList())
        for (const auto& item : c->items())
            if (item.isScalar()) out.push_back(item.text());
    return out;
}

bool NodeDecl::isTemplated() const {
    return !templateName().empty();
}

std::string NodeDecl::templateName() const {
    std::string t = type();
    if (t.rfind("t/", 0) == 0) return t.substr(2);
    if (t.rfind("template/", 0) == 0) return t.substr(9);
    return {};
}

const NodeDecl* Document::findNode(std::string_view name) const {
    for (const auto& n : nodes)
        if (n.name == name) return &n;
    return nullptr;
}

const TemplateDecl* Document::findTemplate(std::string_view name) const {
    for (const auto& t : templates)
        if (t.name == name) return &t;
    return nullptr;
}

bool Document::operator==(const Document& o) const {
    return imports == o.imports && common == o.common && root == o.root && variables == o.variables &&
           set == o.set && vars == o.vars && ros == o.ros && memory == o.memory && templates == o.templates &&
           nodes == o.nodes && samples == o.samples && extra == o.extra && hasNodes == o.hasNodes;
}

} // namespace tp
