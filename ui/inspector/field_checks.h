// What the inspector and the Make Template dialog check as the user types, before anything is applied:
// expressions (SPEC §4), states, variable and node names, and the `expr:` form of an action. Each check
// gives the reason a text is refused (shown in red), or a warning for a text that is accepted.
#pragma once

#include <QString>
#include <QStringList>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tp {
struct Document;
class Value;
} // namespace tp

namespace tp::ui {

// A value as one line, as the forms show it: `x = 1`, `[a, b]`, `{k: v}`.
QString flowText(const Value& v);

struct FieldCheck {
    QString error;   // "" when the text can be applied
    QString warning; // accepted, but worth saying (mixed `&` and `|`)
    bool ok() const { return error.isEmpty(); }
};

// A text of a template's node as the checks below read it: each `$arg` and `~x` becomes the identifier it
// turns into in an instance (`_arg`, `_x`: the same length, so the columns a message gives stay true).
QString asExpanded(const QString& templateText);
// Each `$x` in a template's text must begin with one of the template's `arguments` (`$child_ok` reads as
// `$child` and "_ok", as the expansion reads it); `$name` always does.
FieldCheck checkTemplateText(const QString& text, const QStringList& arguments);

// An expression, or `default`; every identifier is accepted (a name declared nowhere is a warning of the
// document, not a typing mistake). `emptyAllowed`: an empty text removes the field. Messages say the column.
FieldCheck checkExpression(const QString& text, bool emptyAllowed);
// A state: S, F, R, U and their long forms (SPEC §1).
FieldCheck checkState(const QString& text, bool emptyAllowed);
// A variable an action assigns: an identifier [A-Za-z_][A-Za-z0-9_.]*.
FieldCheck checkVariableName(const QString& text);
// A new name for node `current` of `doc`: an identifier that no node of the document, of its templates or
// of their expansion uses (the current name itself is fine). `inTemplate`: `doc` holds a template's nodes,
// whose names may also be `~x` (SPEC §6.1).
FieldCheck checkNodeName(const Document& doc, const QString& current, const QString& text,
                         bool inTemplate = false);

// An action's `expr: "a = b; c = d"` as (target, expression) pairs in order, both trimmed; nullopt when a
// part is not `target = expression` (the reason in `*error`).
using Assignments = std::vector<std::pair<std::string, std::string>>;
std::optional<Assignments> splitAssignments(const std::string& expr, std::string* error = nullptr);
std::string joinAssignments(const Assignments& a);

} // namespace tp::ui
