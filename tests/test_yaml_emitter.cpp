// The YAML emitter: what it writes must read back (with yaml-cpp) as the same tree, and its layout is fixed
// byte for byte, since saved files are diffed and reviewed.
#include "yaml_emitter.h"

#include <QtTest>
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <initializer_list>
#include <random>
#include <utility>

using tp::Value;

namespace {

Value text(std::string s) {
    return Value::scalar(std::move(s));
}

Value listOf(std::initializer_list<Value> items) {
    Value v = Value::list();
    for (const Value& item : items) v.push(item);
    return v;
}

// Entries are pushed, not set(), so that the test controls their order exactly.
Value mapOf(std::initializer_list<std::pair<std::string, Value>> entries) {
    Value v = Value::map();
    for (const auto& [key, value] : entries) v.entries().push_back({key, {}, value});
    return v;
}

// The parsed document as a Value, independent of the project's own reader (which others may be changing).
// A non-scalar or null key becomes a marker that no test value uses, so it cannot compare equal by accident.
Value fromYaml(const YAML::Node& n) {
    switch (n.Type()) {
    case YAML::NodeType::Scalar:
        return text(n.Scalar());
    case YAML::NodeType::Sequence: {
        Value v = Value::list();
        for (const auto& item : n) v.push(fromYaml(item));
        return v;
    }
    case YAML::NodeType::Map: {
        Value v = Value::map();
        for (const auto& kv : n)
            v.entries().push_back(
                {kv.first.IsScalar() ? kv.first.Scalar() : "<not a scalar key>", {}, fromYaml(kv.second)});
        return v;
    }
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
        break;
    }
    return Value::null();
}

// Readable C-style escaping for failure messages.
std::string escaped(const std::string& s) {
    std::string out;
    for (unsigned char c : s) {
        if (c == '\n')
            out += "\\n";
        else if (c == '\t')
            out += "\\t";
        else if (c == '"' || c == '\\')
            out += std::string("\\") + char(c);
        else if (c < 0x20 || c == 0x7F)
            out += "\\x" + QByteArray(1, char(c)).toHex().toStdString();
        else
            out += char(c);
    }
    return out;
}

// A canonical one-line dump, so that a failed comparison shows what differs.
std::string dump(const Value& v) {
    switch (v.kind()) {
    case Value::Kind::Null:
        return "null";
    case Value::Kind::Scalar:
        return "\"" + escaped(v.text()) + "\"";
    case Value::Kind::List: {
        std::string out = "[";
        for (const Value& item : v.items()) out += dump(item) + ",";
        return out + "]";
    }
    case Value::Kind::Map: {
        std::string out = "{";
        for (const auto& e : v.entries()) out += "\"" + escaped(e.key) + "\":" + dump(e.value) + ",";
        return out + "}";
    }
    }
    return "?";
}

// Emits v, parses it back and returns an empty string when the tree is the same, else what went wrong.
std::string roundTripError(const Value& v) {
    const std::string yaml = tp::emitYaml(v);
    try {
        const Value back = fromYaml(YAML::Load(yaml));
        if (back == v) return {};
        return "changed: " + dump(v) + " -> " + dump(back) + "\nYAML:\n" + yaml;
    } catch (const YAML::Exception& e) {
        return std::string("unparsable (") + e.what() + "):\n" + yaml;
    }
}

std::string fetchBytes(const QByteArray& b) {
    return std::string(b.constData(), size_t(b.size()));
}

} // namespace

class TestYamlEmitter : public QObject {
    Q_OBJECT

  private:
    // Scalars that trip up a naive emitter: YAML indicators, null words, whitespace, escapes, flow syntax.
    static void addTrickyScalars() {
        QTest::addColumn<QByteArray>("scalar");
        const std::pair<const char*, QByteArray> rows[] = {
            {"empty", ""},
            {"tilde", "~"},
            {"null", "null"},
            {"Null", "Null"},
            {"NULL", "NULL"},
            {"dash space", "- x"},
            {"dash alone", "-"},
            {"negative", "-1"},
            {"negative fraction", "-.5"},
            {"dash word", "-x"},
            {"colon space", "a: b"},
            {"colon inside", "a:b"},
            {"ends with colon", "ends:"},
            {"leading colon", ":x"},
            {"space hash", "a #b"},
            {"hash inside", "a#b"},
            {"leading hash", "#x"},
            {"bang", "!x"},
            {"ampersand", "&a"},
            {"star", "*a"},
            {"pipe", "|"},
            {"greater", ">"},
            {"single quoted", "'q'"},
            {"double quoted", "\"q\""},
            {"lone double quote", "\""},
            {"inner double quote", "a\"b"},
            {"percent", "%x"},
            {"at", "@x"},
            {"backtick", "`x"},
            {"question", "?x"},
            {"question inside", "a?b"},
            {"leading space", " lead"},
            {"trailing space", "trail "},
            {"newline", "line\nbreak"},
            {"trailing newline", "line\n"},
            {"tab", "tab\t"},
            {"carriage return", "cr\rlf"},
            {"control char", QByteArray("a\x01z")},
            {"nul char", QByteArray("a\0z", 3)},
            {"del char", "a\x7fz"},
            {"backslash", "a\\b"},
            {"brackets", "[x]"},
            {"braces", "{x}"},
            {"comma", "a,b"},
            {"closing bracket inside", "x]"},
            {"closing brace inside", "x}"},
            {"document start", "---"},
            {"document end", "..."},
            {"merge key", "<<"},
            {"unicode", "\xc3\xa9"},
            {"next line", "a\xc2\x85z"},
            {"line separator", "a\xe2\x80\xa8z"},
            {"byte order mark", "\xef\xbb\xbfx"},
            {"invalid utf8", "a\xff"},
            {"latch condition", "~sub = 1 & $mem = 1"},
            {"state condition", "__STATE__$child = SUCCESS"},
            {"bang inside", "x ! 2"},
            {"pipe inside", "a | b"},
            {"memory name", "$name"},
            {"template ref", "${x}"},
            {"yes", "yes"},
            {"false", "false"},
            {"hex number", "0x1F"},
            {"url", "http://x/y#z"},
        };
        for (const auto& [name, value] : rows) QTest::newRow(name) << value;
    }

  private slots:
    void scalarAsValue_data() { addTrickyScalars(); }
    void scalarAsValue() {
        QFETCH(QByteArray, scalar);
        const std::string error = roundTripError(mapOf({{"k", text(fetchBytes(scalar))}}));
        QVERIFY2(error.empty(), error.c_str());
    }

    void scalarAsKey_data() { addTrickyScalars(); }
    void scalarAsKey() {
        QFETCH(QByteArray, scalar);
        const std::string key = fetchBytes(scalar);
        // Top-level, nested and first-in-a-list-item keys are written in three different places.
        const Value doc = mapOf({{key, text("v")},
                                 {"nested", mapOf({{key, text("v")}})},
                                 {"items", listOf({mapOf({{key, text("v")}, {"after", text("w")}})})}});
        const std::string error = roundTripError(doc);
        QVERIFY2(error.empty(), error.c_str());
    }

    // YAML limits an implicit key to 1,024 characters (yaml-cpp counts the bytes as written, so an escaped
    // control character counts 4): longer keys are written `? key` / `: value` and still read back.
    void longKeysReadBack_data() {
        QTest::addColumn<QByteArray>("key");
        QTest::newRow("just under") << QByteArray(1000, 'a');
        QTest::newRow("just over") << QByteArray(1001, 'a');
        QTest::newRow("long") << QByteArray(5000, 'k');
        QTest::newRow("escapes count 4") << QByteArray(300, '\x01');
        QTest::newRow("quoted") << (QByteArray("- ") + QByteArray(2000, 'q'));
    }
    void longKeysReadBack() {
        QFETCH(QByteArray, key);
        const std::string k = fetchBytes(key);
        const Value doc =
            mapOf({{k, text("v")},
                   {"nested", mapOf({{k, mapOf({{"a", text("1")}, {"b", listOf({text("x")})}})}})},
                   {"items", listOf({mapOf({{k, text("v")}, {"after", text("w")}})})},
                   {"list", mapOf({{k, listOf({mapOf({{"c", text("d")}})})}})}});
        const std::string error = roundTripError(doc);
        QVERIFY2(error.empty(), error.c_str());
        const Value flow = mapOf({{k, text("v")}, {"b", text("c")}});
        const std::string line = tp::emitFlow(flow);
        try {
            const Value back = fromYaml(YAML::Load(line));
            QVERIFY2(back == flow, line.c_str());
        } catch (const YAML::Exception& e) {
            QFAIL((std::string("unparsable flow (") + e.what() + ")").c_str());
        }
    }

    void scalarAsFlowItem_data() { addTrickyScalars(); }
    void scalarAsFlowItem() {
        QFETCH(QByteArray, scalar);
        const Value doc = mapOf({{"list", listOf({text("a"), text(fetchBytes(scalar)), text("b")})}});
        const std::string yaml = tp::emitYaml(doc);
        QVERIFY2(yaml.starts_with("list: [a, "), yaml.c_str()); // really written in flow style
        const std::string error = roundTripError(doc);
        QVERIFY2(error.empty(), error.c_str());
    }

    // Plain wherever that is safe (expressions stay readable), quoted with the documented escapes elsewhere.
    void scalarStyle_data() {
        QTest::addColumn<QByteArray>("scalar");
        QTest::addColumn<QByteArray>("expected");
        QTest::newRow("word") << QByteArray("main") << QByteArray("main");
        QTest::newRow("empty") << QByteArray("") << QByteArray("\"\"");
        QTest::newRow("tilde") << QByteArray("~") << QByteArray("\"~\"");
        QTest::newRow("null") << QByteArray("null") << QByteArray("\"null\"");
        QTest::newRow("negative") << QByteArray("-1") << QByteArray("-1");
        QTest::newRow("negative fraction") << QByteArray("-.5") << QByteArray("-.5");
        QTest::newRow("dash space") << QByteArray("- x") << QByteArray("\"- x\"");
        QTest::newRow("latch condition")
            << QByteArray("~sub = 1 & $mem = 1") << QByteArray("~sub = 1 & $mem = 1");
        QTest::newRow("state condition")
            << QByteArray("__STATE__$child = SUCCESS") << QByteArray("__STATE__$child = SUCCESS");
        QTest::newRow("bang inside") << QByteArray("x ! 2") << QByteArray("x ! 2");
        QTest::newRow("pipe inside") << QByteArray("a | b") << QByteArray("a | b");
        QTest::newRow("leading bang") << QByteArray("!x") << QByteArray("\"!x\"");
        QTest::newRow("leading pipe") << QByteArray("|") << QByteArray("\"|\"");
        QTest::newRow("comma in block") << QByteArray("a,b") << QByteArray("a,b");
        QTest::newRow("yes") << QByteArray("yes") << QByteArray("yes");
        QTest::newRow("unicode") << QByteArray("\xc3\xa9") << QByteArray("\xc3\xa9");
        QTest::newRow("quotes") << QByteArray("\"q\"") << QByteArray("\"\\\"q\\\"\"");
        QTest::newRow("backslash quoted") << QByteArray("#a\\b") << QByteArray("\"#a\\\\b\"");
        QTest::newRow("newline") << QByteArray("a\nb") << QByteArray("\"a\\nb\"");
        QTest::newRow("tab") << QByteArray("a\tb") << QByteArray("\"a\\tb\"");
        QTest::newRow("control") << QByteArray("a\x01") << QByteArray("\"a\\x01\"");
        QTest::newRow("carriage return") << QByteArray("a\r") << QByteArray("\"a\\x0D\"");
        QTest::newRow("next line") << QByteArray("\xc2\x85") << QByteArray("\"\\x85\"");
        QTest::newRow("line separator") << QByteArray("\xe2\x80\xa8") << QByteArray("\"\\u2028\"");
        QTest::newRow("trailing space") << QByteArray("a ") << QByteArray("\"a \"");
        QTest::newRow("ends with colon") << QByteArray("a:") << QByteArray("\"a:\"");
    }
    void scalarStyle() {
        QFETCH(QByteArray, scalar);
        QFETCH(QByteArray, expected);
        QCOMPARE(QByteArray::fromStdString(tp::emitScalar(fetchBytes(scalar))), expected);
    }

    // Random strings over an alphabet of YAML-significant characters: whichever style the emitter picks
    // (plain, most often, for the safe ones), the parse must give the same text back in every context.
    void randomScalarsRoundTrip() {
        const char* const alphabet[] = {"a", "b", "1", " ", "-", ":",  "#",        ",",  "[",  "]",  "{",
                                        "}", "?", "!", "&", "*", "|",  ">",        "'",  "\"", "%",  "@",
                                        "`", "~", ".", "$", "=", "\\", "\xc3\xa9", "\n", "\t", "\r", "\x01"};
        std::mt19937 rng(20240601); // fixed seed: a failure is reproducible
        int plain = 0;
        int quoted = 0;
        for (int n = 0; n < 4000; ++n) {
            std::string s;
            const auto length = 1 + rng() % 6;
            for (unsigned i = 0; i < length; ++i) s += alphabet[rng() % std::size(alphabet)];
            ++(tp::emitScalar(s) == s ? plain : quoted);
            const Value doc = mapOf({{s, text(s)},
                                     {"flow", listOf({text(s), text("z")})},
                                     {"block", listOf({mapOf({{s, text(s)}})})}});
            const std::string error = roundTripError(doc);
            QVERIFY2(error.empty(), ("scalar \"" + escaped(s) + "\": " + error).c_str());
        }
        // Both styles must have been exercised, or the test proves nothing about the plain rule.
        QVERIFY(plain > 400);
        QVERIFY(quoted > 400);
    }

    void deterministic() {
        const auto build = [] {
            return mapOf({{"z", text("1")},
                          {"a", listOf({text("x"), Value::null(), mapOf({{"k", text("!v")}})})},
                          {"m", mapOf({{"q", listOf({text("a,b"), text("c")})}})}});
        };
        const std::string first = tp::emitYaml(build());
        QCOMPARE(tp::emitYaml(build()), first);
        QCOMPARE(tp::emitYaml(build()), tp::emitYaml(build()));
        // Entry order is kept, never sorted.
        QVERIFY(first.find("z:") < first.find("a:"));
        QVERIFY(first.find("a:") < first.find("m:"));
    }

    void behaviourTreeExactText() {
        const Value longChildren =
            listOf({text("check_battery_level"), text("wait_for_takeoff_clearance"), text("arm_motors_now"),
                    text("climb_to_cruise_altitude"), text("report_status")});
        const Value doc =
            mapOf({{"common",
                    mapOf({{"root_child", text("main")}, {"parameters", mapOf({{"online", text("1")}})}})},
                   {"variables", mapOf({{"input", listOf({text("error_code"), text("start_tree")})}})},
                   {"nodes", mapOf({{"main", mapOf({{"type", text("sequence")},
                                                    {"children", listOf({text("~cond"), text("go")})}})},
                                    {"~cond", mapOf({{"type", text("condition")},
                                                     {"S", text("~sub = 1 & $mem = 1")},
                                                     {"F", text("__STATE__$child = SUCCESS")},
                                                     {"R", text("default")}})},
                                    {"go", mapOf({{"type", text("sequence")}, {"children", longChildren}})},
                                    {"act", mapOf({{"type", text("action")},
                                                   {"assign", mapOf({{"$mem", text("!1")}})}})}})}});
        const std::string expected = "common:\n"
                                     "  root_child: main\n"
                                     "  parameters:\n"
                                     "    online: 1\n"
                                     "\n"
                                     "variables:\n"
                                     "  input: [error_code, start_tree]\n"
                                     "\n"
                                     "nodes:\n"
                                     "  main:\n"
                                     "    type: sequence\n"
                                     "    children: [~cond, go]\n"
                                     "  ~cond:\n"
                                     "    type: condition\n"
                                     "    S: ~sub = 1 & $mem = 1\n"
                                     "    F: __STATE__$child = SUCCESS\n"
                                     "    R: default\n"
                                     "  go:\n"
                                     "    type: sequence\n"
                                     "    children:\n"
                                     "      - check_battery_level\n"
                                     "      - wait_for_takeoff_clearance\n"
                                     "      - arm_motors_now\n"
                                     "      - climb_to_cruise_altitude\n"
                                     "      - report_status\n"
                                     "  act:\n"
                                     "    type: action\n"
                                     "    assign:\n"
                                     "      $mem: \"!1\"\n";
        QCOMPARE(QString::fromStdString(tp::emitYaml(doc)), QString::fromStdString(expected));
        const std::string error = roundTripError(doc);
        QVERIFY2(error.empty(), error.c_str());
    }

    void nestedListsOfMaps() {
        const Value doc = mapOf(
            {{"steps",
              listOf({mapOf({{"name", text("a")},
                             {"args", listOf({text("1"), text("2")})},
                             {"sub", listOf({mapOf({{"k", text("v")}}),
                                             listOf({text("x"), mapOf({{"y", text("1")}, {"z", text("2")}})}),
                                             Value::list(), Value::map(), Value::null()})}}),
                      text("plain")})}});
        const std::string expected = "steps:\n"
                                     "  - name: a\n"
                                     "    args: [1, 2]\n"
                                     "    sub:\n"
                                     "      - k: v\n"
                                     "      - - x\n"
                                     "        - y: 1\n"
                                     "          z: 2\n"
                                     "      - []\n"
                                     "      - {}\n"
                                     "      - ~\n"
                                     "  - plain\n";
        QCOMPARE(QString::fromStdString(tp::emitYaml(doc)), QString::fromStdString(expected));
        const std::string error = roundTripError(doc);
        QVERIFY2(error.empty(), error.c_str());
    }

    void nullAndEmpty() {
        const Value doc = mapOf({{"a", Value::null()}, {"b", Value::list()}, {"c", Value::map()}});
        QCOMPARE(QString::fromStdString(tp::emitYaml(doc)), QString("a: ~\n\nb: []\n\nc: {}\n"));
        const std::string error = roundTripError(doc);
        QVERIFY2(error.empty(), error.c_str());
        QCOMPARE(QString::fromStdString(tp::emitYaml(listOf({Value::null(), text("~")}))),
                 QString("[~, \"~\"]\n"));
    }

    void rootKinds() {
        QCOMPARE(QString::fromStdString(tp::emitYaml(Value::null())), QString("~\n"));
        QCOMPARE(QString::fromStdString(tp::emitYaml(Value::map())), QString("{}\n"));
        QCOMPARE(QString::fromStdString(tp::emitYaml(Value::list())), QString("[]\n"));
        QCOMPARE(QString::fromStdString(tp::emitYaml(text("a: b"))), QString("\"a: b\"\n"));
        QCOMPARE(QString::fromStdString(tp::emitYaml(listOf({mapOf({{"a", text("1")}, {"b", text("2")}})}))),
                 QString("- a: 1\n  b: 2\n"));
        for (const Value& v : {Value::null(), Value::map(), text("-1"), listOf({listOf({text("x")})})}) {
            const std::string error = roundTripError(v);
            QVERIFY2(error.empty(), error.c_str());
        }
    }

    // Blank lines separate top-level sections only; the file ends with exactly one newline.
    void blankLinesAndFinalNewline() {
        const Value doc =
            mapOf({{"a", mapOf({{"x", text("1")}, {"y", mapOf({{"z", text("2")}})}})}, {"b", text("3")}});
        const std::string yaml = tp::emitYaml(doc);
        QCOMPARE(QString::fromStdString(yaml), QString("a:\n  x: 1\n  y:\n    z: 2\n\nb: 3\n"));
        QVERIFY(yaml.ends_with("3\n") && !yaml.ends_with("\n\n"));
    }

    // A document written an entry at a time (as `expand` streams its nodes) is emitYaml's, byte for byte:
    // the flow-list width counts the entry's column, a long key is written explicitly at that column too.
    void entriesMakeTheDocument() {
        const std::string longKey(1200, 'k');
        const Value nodes =
            mapOf({{"root", mapOf({{"type", text("sequence")},
                                   {"children", listOf({text("a"), text(std::string(90, 'b'))})}})},
                   {longKey, mapOf({{"type", text("condition")}, {"S", text("x > 1: y")}})},
                   {"empty", mapOf({})}});
        const Value doc = mapOf({{"vars", mapOf({{"x", text("0")}})}, {"nodes", nodes}});
        std::string pieces = tp::emitEntry("vars", *doc.find("vars"), 0) + "\nnodes:\n";
        for (const auto& e : nodes.entries()) pieces += tp::emitEntry(e.key, e.value, 2);
        QCOMPARE(QString::fromStdString(pieces), QString::fromStdString(tp::emitYaml(doc)));
        QVERIFY(pieces.find("  ? " + longKey + "\n  :\n") != std::string::npos);
    }

    // The flow line, key and indentation included, may use exactly flowListWidth columns.
    void flowListWidth() {
        const auto one = [](std::string item) { return listOf({text(std::move(item))}); };
        // "k: [" + 95 + "]" = 100 columns.
        QCOMPARE(QString::fromStdString(tp::emitYaml(mapOf({{"k", one(std::string(95, 'x'))}}))),
                 QString::fromStdString("k: [" + std::string(95, 'x') + "]\n"));
        QCOMPARE(QString::fromStdString(tp::emitYaml(mapOf({{"k", one(std::string(96, 'x'))}}))),
                 QString::fromStdString("k:\n  - " + std::string(96, 'x') + "\n"));
        // Nested: two columns of indentation count too.
        QCOMPARE(
            QString::fromStdString(tp::emitYaml(mapOf({{"a", mapOf({{"k", one(std::string(94, 'x'))}})}}))),
            QString::fromStdString("a:\n  k:\n    - " + std::string(94, 'x') + "\n"));
        // A list item: "- [" + 96 + "]" = 100.
        QCOMPARE(QString::fromStdString(tp::emitYaml(listOf({one(std::string(96, 'x'))}))),
                 QString::fromStdString("- [" + std::string(96, 'x') + "]\n"));
        // Columns are characters, not bytes: 95 x `é` (190 bytes) still fits.
        std::string accents;
        for (int i = 0; i < 95; ++i) accents += "\xc3\xa9";
        QCOMPARE(QString::fromStdString(tp::emitYaml(mapOf({{"k", one(accents)}}))),
                 QString::fromStdString("k: [" + accents + "]\n"));
        // A narrower option applies.
        tp::EmitOptions narrow;
        narrow.flowListWidth = 10;
        QCOMPARE(
            QString::fromStdString(tp::emitYaml(mapOf({{"k", listOf({text("ab"), text("cd")})}}), narrow)),
            QString("k:\n  - ab\n  - cd\n"));
        QCOMPARE(
            QString::fromStdString(tp::emitYaml(mapOf({{"k", listOf({text("ab"), text("c")})}}), narrow)),
            QString("k: [ab, c]\n"));
    }

    void indentOption() {
        tp::EmitOptions wide;
        wide.indent = 4;
        const Value doc = mapOf(
            {{"root", mapOf({{"m", mapOf({{"k", text("v")}})},
                             {"l", listOf({mapOf({{"a", text("1")}, {"b", text("2")}}), text("x")})}})}});
        QCOMPARE(QString::fromStdString(tp::emitYaml(doc, wide)), QString("root:\n"
                                                                          "    m:\n"
                                                                          "        k: v\n"
                                                                          "    l:\n"
                                                                          "        -   a: 1\n"
                                                                          "            b: 2\n"
                                                                          "        -   x\n"));
        const Value back = fromYaml(YAML::Load(tp::emitYaml(doc, wide)));
        QVERIFY2(back == doc, dump(back).c_str());
    }
};

QTEST_APPLESS_MAIN(TestYamlEmitter)
#include "test_yaml_emitter.moc"
