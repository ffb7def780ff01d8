#include "value_text.h"

#include "js_heap.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace tp::ui::valuetext {

Kind kindOf(const std::string& text) {
    if (text.empty()) return Kind::Undefined;
    switch (text.front()) {
    case '{':
        return Kind::Object;
    case '[':
        return Kind::Array;
    case '"':
        return Kind::String;
    case 't':
    case 'f':
        return text == "function" ? Kind::Function : Kind::Boolean;
    case 'n':
        return Kind::Null;
    case 'u':
        return Kind::Undefined;
    default:
        return Kind::Number; // digits, '-', NaN, Infinity
    }
}

Kind kindOf(const QJsonValue& v) {
    switch (v.type()) {
    case QJsonValue::Bool:
        return Kind::Boolean;
    case QJsonValue::Double:
        return Kind::Number;
    case QJsonValue::String:
        return Kind::String;
    case QJsonValue::Array:
        return Kind::Array;
    case QJsonValue::Object:
        return Kind::Object;
    case QJsonValue::Null:
        return Kind::Null;
    case QJsonValue::Undefined:
        break;
    }
    return Kind::Undefined;
}

QString kindName(Kind k) {
    switch (k) {
    case Kind::Number:
        return QStringLiteral("number");
    case Kind::String:
        return QStringLiteral("string");
    case Kind::Boolean:
        return QStringLiteral("boolean");
    case Kind::Null:
        return QStringLiteral("null");
    case Kind::Undefined:
        return QStringLiteral("undefined");
    case Kind::Object:
        return QStringLiteral("object");
    case Kind::Array:
        return QStringLiteral("array");
    case Kind::Function:
        return QStringLiteral("function");
    }
    return {};
}

bool hasMembers(const std::string& text) {
    return (text.size() > 2 && (text.front() == '{' || text.front() == '['));
}

bool hasMembers(const QJsonValue& v) {
    return (v.isObject() && !v.toObject().isEmpty()) || (v.isArray() && !v.toArray().isEmpty());
}

std::optional<QJsonValue> parse(const std::string& text) {
    if (text.empty()) return std::nullopt;
    const Kind k = kindOf(text);
    if (k == Kind::Undefined || k == Kind::Function) return std::nullopt;
    QByteArray json;
    json.reserve(static_cast<qsizetype>(text.size()) + 2);
    json.append('[').append(text.data(), static_cast<qsizetype>(text.size())).append(']');
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &error);
    if (error.error != QJsonParseError::NoError || !doc.isArray() || doc.array().isEmpty())
        return std::nullopt;
    return doc.array().at(0);
}

QString textOf(const QJsonValue& v) {
    switch (v.type()) {
    case QJsonValue::Double:
        return QString::fromStdString(numberText(v.toDouble()));
    case QJsonValue::Bool:
        return v.toBool() ? QStringLiteral("true") : QStringLiteral("false");
    case QJsonValue::Null:
        return QStringLiteral("null");
    case QJsonValue::Undefined:
        return QStringLiteral("undefined");
    case QJsonValue::Object:
        return QString::fromUtf8(QJsonDocument(v.toObject()).toJson(QJsonDocument::Compact));
    case QJsonValue::Array:
        return QString::fromUtf8(QJsonDocument(v.toArray()).toJson(QJsonDocument::Compact));
    case QJsonValue::String: {
        // Quoted and escaped as JSON writes it: the array's brackets taken off.
        const QByteArray a = QJsonDocument(QJsonArray{v}).toJson(QJsonDocument::Compact);
        return QString::fromUtf8(a.mid(1, a.size() - 2));
    }
    }
    return {};
}

QString shortened(const QString& text, int max) {
    if (text.size() <= max) return text;
    return text.left(max) + QChar(0x2026);
}

} // namespace tp::ui::valuetext
