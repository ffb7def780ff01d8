// What "Make Template from Selection" would do, worked out on a copy of the document: the choices the
// dialog offers (which fields can become value arguments, free argument and template names) and the
// resulting template and instance as YAML, for the live preview.
#pragma once

#include "document.h"
#include "document_edit.h"

#include <QString>

#include <string>
#include <utility>
#include <vector>

namespace tp {
class TemplateLibrary;
}

namespace tp::ui {

struct MakeTemplatePreview {
    bool ok = false;
    QString error;        // why makeTemplate refuses the choices
    QString templateYaml; // `templates: {NAME: ...}`
    QString instanceYaml; // `nodes: {root: {type: t/NAME, ...}}`
};
MakeTemplatePreview previewMakeTemplate(const Document& doc, const MakeTemplateSpec& spec);

// The fields of `node` that can become value arguments: texts and lists of texts, except `type`,
// `children`, `parent` and the view fields.
std::vector<const Value::Entry*> argumentFields(const NodeDecl& node);
// A field as the dialog lists it: `check.S = x > 0`.
QString fieldLabel(const std::string& node, const Value::Entry& field);

// "" when `name` can be the new template's name, else why not (not an identifier, taken by a template of
// the document, of its imports or of the built-in library).
QString templateNameProblem(const Document& doc, const TemplateLibrary& lib, const QString& name);
// `base` when it is free as a template name, else base_2, base_3, ...
std::string freeTemplateName(const Document& doc, const TemplateLibrary& lib, const std::string& base);

} // namespace tp::ui
