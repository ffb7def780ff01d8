#include "make_template_preview.h"

#include "expander.h"
#include "template_library.h"
#include "yaml_emitter.h"

#include <QCoreApplication>

namespace tp::ui {

namespace {

QString tr(const char* s) {
    return QCoreApplication::translate("tp::ui::MakeTemplatePreview", s);
}

QString flow(const Value& v) {
    if (v.isScalar()) return QString::fromStdString(v.text());
    QStringList parts;
    for (const Value& i : v.items()) parts << flow(i);
    return QLatin1Char('[') + parts.join(QStringLiteral(", ")) + QLatin1Char(']');
}

bool taken(const Document& doc, const TemplateLibrary& lib, const std::string& name) {
    return doc.findTemplate(name) || lib.find(name) || builtinTemplates().find(name);
}

} // namespace

MakeTemplatePreview previewMakeTemplate(const Document& doc, const MakeTemplateSpec& spec) {
    MakeTemplatePreview out;
    Document copy = doc;
    std::string error;
    if (!makeTemplate(copy, spec, &error)) {
        out.error = QString::fromStdString(error);
        return out;
    }
    const TemplateDecl* t = copy.findTemplate(spec.templateName);
    const NodeDecl* instance = copy.findNode(spec.root);
    if (!t || !instance) {
        out.error = tr("the template was not made");
        return out;
    }
    Value templates = Value::map(), nodes = Value::map();
    Value tmap = Value::map(), nmap = Value::map();
    tmap.set(t->name, t->body);
    templates.set("templates", tmap);
    nmap.set(instance->name, instance->body);
    nodes.set("nodes", nmap);
    out.ok = true;
    out.templateYaml = QString::fromStdString(emitYaml(templates));
    out.instanceYaml = QString::fromStdString(emitYaml(nodes));
    return out;
}

std::vector<const Value::Entry*> argumentFields(const NodeDecl& node) {
    std::vector<const Value::Entry*> out;
    for (const Value::Entry& e : node.body.entries()) {
        if (e.key == "type" || e.key == "children" || e.key == "parent" || isViewField(e.key)) continue;
        bool texts = e.value.isScalar();
        if (e.value.isList()) {
            texts = true;
            for (const Value& i : e.value.items()) texts = texts && i.isScalar();
        }
        if (texts) out.push_back(&e);
    }
    return out;
}

QString fieldLabel(const std::string& node, const Value::Entry& field) {
    return QStringLiteral("%1.%2 = %3")
        .arg(QString::fromStdString(node), QString::fromStdString(field.key), flow(field.value));
}

QString templateNameProblem(const Document& doc, const TemplateLibrary& lib, const QString& name) {
    const std::string n = name.toStdString();
    if (n.empty()) return tr("the template needs a name");
    if (!isValidNodeName(n, false))
        return tr("`%1` is not a valid template name: letters, digits, `_` and `.`, not starting with a "
                  "digit")
            .arg(name);
    if (taken(doc, lib, n)) return tr("a template named `%1` already exists").arg(name);
    return {};
}

std::string freeTemplateName(const Document& doc, const TemplateLibrary& lib, const std::string& base) {
    if (!taken(doc, lib, base)) return base;
    for (int i = 2;; ++i)
        if (std::string n = base + "_" + std::to_string(i); !taken(doc, lib, n)) return n;
}

} // namespace tp::ui
