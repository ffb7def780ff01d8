#include "template_preview.h"

#include "document_edit.h"
#include "document_io.h"

#include <map>
#include <set>

namespace tp::ui {
namespace {

bool isArgumentRef(const Value& v) {
    return v.isScalar() && v.text().size() > 1 && v.text()[0] == '$';
}

// The arguments of template `t` that are nodes: those its view `children` names, each with whether it
// is a list argument (`children: $children`) or one node (`children: [$child]`).
std::map<std::string, bool> nodeArguments(const TemplateDecl& t) {
    std::map<std::string, bool> out;
    const Value* vc = t.body.find("children");
    if (!vc) return out;
    if (isArgumentRef(*vc)) out[vc->text().substr(1)] = true;
    for (const Value& i : vc->items())
        if (isArgumentRef(i)) out.emplace(i.text().substr(1), false);
    return out;
}

class SlotFinder {
  public:
    SlotFinder(const NodeList& nodes, const TemplateLibrary& lib) : lib_(lib) {
        for (const NodeDecl& n : nodes) declared_.insert(n.name);
    }

    // Records the argument slots `n` uses as nodes. A whole list argument (`children: $kids`) becomes a
    // one-item list, so that the preview reads it as one child.
    void visit(NodeDecl& n) {
        if (!n.body.isMap()) return;
        if (Value* ch = n.body.find("children")) slotsIn(*ch);
        if (!n.isTemplated()) return;
        const TemplateDecl* inner = lib_.find(n.templateName());
        if (!inner) return;
        for (const auto& [arg, isList] : nodeArguments(*inner))
            if (Value* v = n.body.find(arg)) {
                if (isList || v->isList())
                    slotsIn(*v);
                else if (isArgumentRef(*v))
                    use(v->text());
            }
    }

    const std::vector<std::string>& slots() const { return slots_; }

  private:
    void slotsIn(Value& list) {
        if (isArgumentRef(list) && use(list.text())) {
            Value one = Value::list(list.loc);
            one.push(list);
            list = std::move(one);
            return;
        }
        for (const Value& i : list.items())
            if (isArgumentRef(i)) use(i.text());
    }
    // Whether `name` is an argument slot (not a node of the collection).
    bool use(const std::string& name) {
        if (declared_.count(name)) return false;
        if (seen_.insert(name).second) slots_.push_back(name);
        return true;
    }

    const TemplateLibrary& lib_;
    std::set<std::string> declared_, seen_;
    std::vector<std::string> slots_;
};

NodeDecl placeholder(const std::string& name) {
    Value body = Value::map();
    body.set("type", Value::scalar("condition"));
    body.set("S", Value::scalar("default")); // a valid leaf: the stand-in never matters
    body.set("class", Value::scalar(kPlaceholderClass));
    return {name, {}, std::move(body)};
}

} // namespace

TemplatePreview makeTemplatePreview(const TemplateDecl& t, const Document& host,
                                    const TemplateLibrary& library) {
    TemplatePreview out;
    NodeList nodes = templateNodes(t);
    SlotFinder slots(nodes, library);
    for (NodeDecl& n : nodes) {
        slots.visit(n);
        if (n.name == "$name") out.hasNameNode = true;
    }
    out.placeholders = slots.slots();
    out.hasUnpack = t.body.find("unpack") != nullptr;
    for (const std::string& p : out.placeholders) nodes.push_back(placeholder(p));

    Document doc;
    doc.path = host.path;
    doc.imports = host.imports;
    doc.templates = host.templates;
    doc.root = Value::scalar("$name");
    doc.nodes = std::move(nodes);
    doc.hasNodes = true;
    out.yaml = saveDocument(doc);
    return out;
}

} // namespace tp::ui
