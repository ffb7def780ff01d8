// Value texts of the JavaScript memory (see js_heap.h: JSON, or undefined / NaN / Infinity / -Infinity /
// function) as the panels show them: what kind of value a text is, the JSON parsed with QJsonDocument for
// the Memory dock's tree of objects and arrays, and a bounded one-line form so that a large object never
// makes a row slow to paint.
#pragma once

#include <QJsonValue>
#include <QString>

#include <optional>
#include <string>

namespace tp::ui::valuetext {

enum class Kind { Number, String, Boolean, Null, Undefined, Object, Array, Function };

// From the text's first characters: no parsing.
Kind kindOf(const std::string& text);
Kind kindOf(const QJsonValue& v);
QString kindName(Kind k); // "number", "string", "object", ...
// An object or array with at least one member: a row that expands.
bool hasMembers(const std::string& text);
bool hasMembers(const QJsonValue& v);

// The JSON of a value text (a primitive is read as `[text]`, element 0); nullopt for the texts that are
// not JSON (undefined, NaN, Infinity, -Infinity, function) or do not read.
std::optional<QJsonValue> parse(const std::string& text);
// A parsed value as one line of compact JSON (numbers shortest, as the engine writes them). QJsonObject
// orders keys alphabetically, so inner objects read in that order.
QString textOf(const QJsonValue& v);
// At most `max` characters, with an ellipsis when cut.
QString shortened(const QString& text, int max = 300);

} // namespace tp::ui::valuetext
