#include "template_signature.h"

#include "yaml_emitter.h"

#include <algorithm>

namespace tp {

namespace {

// How `$arg` is used in a `children` value: a whole-list scalar, or items of a list.
void scanChildren(const Value& children, std::vector<TemplateArgument>& args) {
    for (TemplateArgument& a : args) {
        const std::string ref = "$" + a.name;
        if (children.isScalar() && children.text() == ref) a.list = a.node = true;
        for (const Value& item : children.items())
            if (item.isScalar() && item.text() == ref) a.node = true;
    }
}

void scanNodes(const Value& nodes, std::vector<TemplateArgument>& args) {
    for (const Value::Entry& n : nodes.entries()) {
        if (const Value* c = n.value.find("children")) scanChildren(*c, args);
        // A templated member passing `$arg` on as a node argument: a `child: $arg` of a latch and the like
        // are node names too when the argument is named like one.
        if (const Value* type = n.value.find("type"); type && type->text().rfind("t/", 0) == 0)
            for (const Value::Entry& f : n.value.entries())
                for (TemplateArgument& a : args)
                    if (f.key != "type" && f.value.isScalar() && f.value.text() == "$" + a.name &&
                        (f.key == "child" || f.key == "children"))
                        a.node = true;
    }
}

} // namespace

std::vector<TemplateArgument> templateArguments(const TemplateDecl& t) {
    std::vector<TemplateArgument> out;
    const Value* args = t.body.find("args");
    if (args) {
        if (const Value* req = args->find("required")) {
            for (const Value& r : req->items())
                if (r.isScalar()) out.push_back({r.text(), true, {}, false, false});
            if (req->isScalar()) out.push_back({req->text(), true, {}, false, false});
        }
        if (const Value* opt = args->find("optional"))
            for (const Value::Entry& e : opt->entries())
                out.push_back({e.key, false, e.value, e.value.isList(), false});
        if (const Value* construct = args->find("construct"))
            for (const Value::Entry& e : construct->entries())
                if (const Value* from = e.value.find("from"))
                    for (TemplateArgument& a : out)
                        if (a.name == from->text()) a.list = true;
    }
    if (const Value* unpack = t.body.find("unpack"))
        for (const Value::Entry& e : unpack->entries())
            for (TemplateArgument& a : out)
                if (a.name == e.key) a.list = true;
    if (const Value* nodes = t.body.find("nodes")) scanNodes(*nodes, out);
    if (const Value* view = t.body.find("children")) scanChildren(*view, out);
    if (const Value* unpack = t.body.find("unpack"))
        for (const Value::Entry& e : unpack->entries())
            if (const Value* nodes = e.value.find("nodes")) scanNodes(*nodes, out);
    return out;
}

std::string signatureText(const std::vector<TemplateArgument>& args) {
    std::string s;
    for (const TemplateArgument& a : args) {
        if (!s.empty()) s += ", ";
        s += a.name;
        if (a.list) s += "[]";
        if (a.required) s += "*";
        if (!a.required && !a.defaultValue.isNull()) {
            std::string d = a.defaultValue.text();
            if (a.defaultValue.isList()) {
                d = "[";
                for (const Value& i : a.defaultValue.items())
                    d += (d.size() > 1 ? ", " : "") + emitScalar(i.text());
                d += "]";
            }
            s += " = " + (d.empty() ? std::string("\"\"") : d);
        }
    }
    return s;
}

} // namespace tp
