#include "field_checks.h"

#include "document_edit.h"
#include "expression.h"
#include "state.h"
#include "value.h"

#include <QStringList>

#include <algorithm>

#include <QCoreApplication>

namespace tp::ui {

namespace {

QString tr(const char* s) {
    return QCoreApplication::translate("tp::ui::FieldChecks", s);
}

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r\n");
    if (b == std::string::npos) return {};
    const auto e = s.find_last_not_of(" \t\r\n");
    return s.substr(b, e - b + 1);
}

bool isIdentifier(const QString& s) {
    // The node-name rule outside templates is exactly the identifier rule of expressions.
    return isValidNodeName(s.toStdString(), false);
}

} // namespace

QString asExpanded(const QString& templateText) {
    QString out = templateText;
    for (qsizetype i = 0; i + 1 < out.size(); ++i)
        if ((out[i] == u'$' || out[i] == u'~') && (out[i + 1].isLetterOrNumber() || out[i + 1] == u'_'))
            out[i] = u'_';
    return out;
}

FieldCheck checkTemplateText(const QString& text, const QStringList& arguments) {
    const auto identChar = [](QChar c) { return c.isLetterOrNumber() || c == u'_'; };
    for (qsizetype i = 0; i + 1 < text.size(); ++i) {
        if (text[i] != u'$' || !identChar(text[i + 1])) continue;
        qsizetype end = i + 1;
        while (end < text.size() && identChar(text[end])) ++end;
        const QString run = text.mid(i + 1, end - i - 1);
        const bool known = run.startsWith(QLatin1String("name")) ||
                           std::any_of(arguments.begin(), arguments.end(),
                                       [&](const QString& a) { return !a.isEmpty() && run.startsWith(a); });
        if (!known)
            return {
                tr("`$%1` is not an argument of the template (%2)")
                    .arg(run, arguments.isEmpty() ? tr("it has none") : arguments.join(QStringLiteral(", "))),
                {}};
    }
    return {};
}

FieldCheck checkExpression(const QString& text, bool emptyAllowed) {
    const QString t = text.trimmed();
    if (t.isEmpty()) return emptyAllowed ? FieldCheck{} : FieldCheck{tr("an expression is needed here"), {}};
    if (t == QLatin1String("default")) return {};
    const std::string s = text.toStdString();
    ExprResult r = compileExpression(s, [](std::string_view, int) { return 0; });
    FieldCheck out;
    for (const ExprDiag& d : r.diags) {
        const QString m = tr("column %1: %2").arg(d.column).arg(QString::fromStdString(d.message));
        if (d.error && out.error.isEmpty()) out.error = m;
        if (!d.error && out.warning.isEmpty()) out.warning = m;
    }
    if (!r.expr && out.error.isEmpty()) out.error = tr("not an expression");
    return out;
}

FieldCheck checkState(const QString& text, bool emptyAllowed) {
    const QString t = text.trimmed();
    if (t.isEmpty()) return emptyAllowed ? FieldCheck{} : FieldCheck{tr("a state is needed here"), {}};
    if (parseState(t.toStdString())) return {};
    return {tr("not a state: write S, F or R (or SUCCESS, FAILURE, RUNNING)"), {}};
}

FieldCheck checkVariableName(const QString& text) {
    const QString t = text.trimmed();
    if (t.isEmpty()) return {tr("a variable name is needed here"), {}};
    if (!isIdentifier(t))
        return {
            tr("`%1` is not a variable name: letters, digits, `_` and `.`, not starting with a digit").arg(t),
            {}};
    return {};
}

FieldCheck checkNodeName(const Document& doc, const QString& current, const QString& text, bool inTemplate) {
    if (text.isEmpty()) return {tr("a node needs a name"), {}};
    if (text == current) return {};
    if (inTemplate && text.startsWith(u'$'))
        return {tr("`%1`: a `$` name stands for an argument; name a template's node plainly or with `~`")
                    .arg(text),
                {}};
    if (!isValidNodeName(text.toStdString(), inTemplate))
        return {inTemplate ? tr("`%1` is not a valid name: an identifier, or `~` and an identifier").arg(text)
                           : tr("`%1` is not a valid name: letters, digits, `_` and `.`, not starting with a "
                                "digit")
                                 .arg(text),
                {}};
    if (uniqueName(doc, text.toStdString()) != text.toStdString())
        return {tr("`%1` is already used, by a node or by a name a template makes").arg(text), {}};
    return {};
}

std::optional<Assignments> splitAssignments(const std::string& expr, std::string* error) {
    // The same split as the compiler's (core/program.cpp): `;` separates, the first lone `=` assigns.
    Assignments out;
    std::size_t pos = 0;
    while (pos <= expr.size()) {
        std::size_t end = expr.find(';', pos);
        if (end == std::string::npos) end = expr.size();
        const std::string part = expr.substr(pos, end - pos);
        pos = end + 1;
        if (trim(part).empty()) continue;
        const std::size_t eq = part.find('=');
        const bool compare = eq != std::string::npos &&
                             ((eq + 1 < part.size() && part[eq + 1] == '=') ||
                              (eq > 0 && std::string("!<>").find(part[eq - 1]) != std::string::npos));
        if (eq == std::string::npos || compare) {
            if (error) *error = "expected `variable = expression`: `" + trim(part) + "`";
            return std::nullopt;
        }
        out.emplace_back(trim(part.substr(0, eq)), trim(part.substr(eq + 1)));
    }
    return out;
}

std::string joinAssignments(const Assignments& a) {
    std::string s;
    for (const auto& [target, value] : a) {
        if (!s.empty()) s += "; ";
        s += target + " = " + value;
    }
    return s;
}

QString flowText(const Value& v) {
    if (v.isScalar()) return QString::fromStdString(v.text());
    QStringList parts;
    if (v.isList())
        for (const Value& i : v.items()) parts << flowText(i);
    else if (v.isMap())
        for (const auto& e : v.entries())
            parts << QString::fromStdString(e.key) + QStringLiteral(": ") + flowText(e.value);
    else
        return {};
    return (v.isList() ? QStringLiteral("[") : QStringLiteral("{")) + parts.join(QStringLiteral(", ")) +
           (v.isList() ? QStringLiteral("]") : QStringLiteral("}"));
}

} // namespace tp::ui
