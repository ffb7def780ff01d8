// The YAML reader, which builds Values from yaml-cpp's events: it gives the same tree, locations, `quoted`
// flags and diagnostics as a conversion of yaml-cpp's node tree (the reader it replaced), on hand-written
// inputs and on random edits of them; and, for every scalar, the place of each character as written (block
// and multi-line scalars, escapes, tags, CRLF, a BOM), also after a template substitution.
#include "substitution.h"
#include "yaml_reader.h"

#include <QtTest>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

using tp::SourceLoc;
using tp::Value;

namespace {

// ---- The reference: yaml-cpp's node tree converted as the reader did before it used events.

SourceLoc locOf(const YAML::Mark& m, const std::string* file) {
    if (m.line < 0) return {file, 0, 0};
    return {file, m.line + 1, m.column + 1};
}

Value convert(const YAML::Node& n, const std::string* file, tp::Diagnostics& diags) {
    SourceLoc loc = locOf(n.Mark(), file);
    switch (n.Type()) {
    case YAML::NodeType::Scalar: {
        Value v = Value::scalar(n.Scalar(), loc);
        v.quoted = n.Tag() == "!";
        return v;
    }
    case YAML::NodeType::Sequence: {
        Value v = Value::list(loc);
        for (const auto& item : n) v.push(convert(item, file, diags));
        return v;
    }
    case YAML::NodeType::Map: {
        Value v = Value::map(loc);
        std::unordered_map<std::string, SourceLoc> seen;
        for (const auto& kv : n) {
            SourceLoc keyLoc = locOf(kv.first.Mark(), file);
            if (!kv.first.IsScalar()) {
                diags.error(keyLoc, "a map key must be a plain text, not a list or a map");
                continue;
            }
            const std::string& key = kv.first.Scalar();
            auto [it, fresh] = seen.emplace(key, keyLoc);
            if (!fresh) {
                diags.error(keyLoc, "duplicate key `" + key + "` (first written at line " +
                                        std::to_string(it->second.line) + "); the second is ignored");
                continue;
            }
            v.entries().push_back({key, keyLoc, convert(kv.second, file, diags)});
        }
        return v;
    }
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
        break;
    }
    return Value::null(loc);
}

std::optional<Value> referenceRead(const std::string& text, tp::Diagnostics& diags) {
    const std::string* file = tp::internPath("in.yaml");
    try {
        return convert(YAML::Load(text), file, diags);
    } catch (const YAML::Exception& e) {
        diags.error(locOf(e.mark, file), "YAML syntax error: " + e.msg);
    }
    return std::nullopt;
}

std::string where(const SourceLoc& l) {
    return std::to_string(l.line) + ":" + std::to_string(l.column);
}

// The first difference between two trees (kind, text, quoted, locations, keys), or "".
std::string difference(const Value& a, const Value& b, const std::string& path) {
    if (a.kind() != b.kind()) return path + ": kind differs";
    if (where(a.loc) != where(b.loc)) return path + ": at " + where(a.loc) + ", expected " + where(b.loc);
    if (a.loc.file != b.loc.file) return path + ": file differs";
    if (a.isScalar()) {
        if (a.text() != b.text()) return path + ": text `" + a.text() + "`, expected `" + b.text() + "`";
        if (a.quoted != b.quoted) return path + ": quoted differs";
    }
    if (a.items().size() != b.items().size()) return path + ": item count differs";
    for (std::size_t i = 0; i < a.items().size(); ++i)
        if (std::string d = difference(a.items()[i], b.items()[i], path + "[" + std::to_string(i) + "]");
            !d.empty())
            return d;
    if (a.entries().size() != b.entries().size()) return path + ": entry count differs";
    for (std::size_t i = 0; i < a.entries().size(); ++i) {
        const auto& x = a.entries()[i];
        const auto& y = b.entries()[i];
        if (x.key != y.key) return path + ": key `" + x.key + "`, expected `" + y.key + "`";
        if (where(x.keyLoc) != where(y.keyLoc)) return path + "." + x.key + ": key location differs";
        if (std::string d = difference(x.value, y.value, path + "." + x.key); !d.empty()) return d;
    }
    return {};
}

// Reads `text` both ways; returns "" when they agree.
std::string compareWithReference(const std::string& text) {
    tp::Diagnostics got, want;
    std::optional<Value> a = tp::readYaml(text, "in.yaml", got);
    std::optional<Value> b = referenceRead(text, want);
    if (got.formatAll() != want.formatAll())
        return "diagnostics differ:\n" + got.formatAll() + "expected:\n" + want.formatAll();
    if (a.has_value() != b.has_value()) return "one read failed, the other did not";
    if (!a) return {};
    return difference(*a, *b, "$");
}

const std::vector<std::string>& corpus() {
    static const std::vector<std::string> texts = [] {
        std::vector<std::string> v = {
            "",
            "# only a comment\n",
            "---\n",
            "plain\n",
            "\"quoted\"\n",
            "- a\n- 'b'\n- \"c\"\n- ~\n- null\n- \"~\"\n- \n- [1, 2, {x: y}]\n",
            "a: 1\nb:\nc: ~\nd: \"\"\ne: ''\nf: !!str 12\ng: !custom x\n\"h\": 1\n'i': 2\n",
            "a: {x: 1, x: 2}\na: 3\nb: [1, {y: 1, y: 2}]\n",
            "? [1, 2]\n: list key\n? {k: v}\n: map key\n~: null key\nok: 1\n",
            "? [1, {d: 1, d: 2}]\n: {e: 1, e: 2}\nafter: 1\n",
            "<<: {a: 1}\nb: 2\n",
            "s: |\n  line 1\n   indented\n\n  line 3\nf: >-\n  folded\n  text\n\n  para\nk: |+\n  keep\n\n",
            "p: a plain\n  scalar over\n\n  three lines\nq: \"a quoted\n  one \\t with\\x41 escapes \\\n  "
            "and a break\"\nr: 'it''s\n  single'\n",
            "nodes:\n  c: {type: condition, S: x = 1 &\n      y = = 1, R: default}\n",
            "a: &anchor 1\nb: &m {k: v}\n",
            "a: 1\r\nb: \"x\"\r\nc: d\r\n  e\r\n",
            "\xEF\xBB\xBF"
            "a: 1\nb: \"x y\"\n",
            "a:\tb\n",
            "a: 1\n---\nb: [\n",
            "a: [1, 2\n",
            "a: {b: 1\n",
            "a: b: c\n",
            "a: 'unterminated\n",
            "- a\nb: 1\n",
            "a: \"\\q\"\n",
            "a: 1\n a: 2\n",
        };
        std::string many = "m:\n";
        for (int i = 0; i < 40; ++i) many += "  k" + std::to_string(i % 33) + ": " + std::to_string(i) + "\n";
        v.push_back(many);
        // Past several growths of the key index, duplicates among them.
        std::string more = "m: {";
        for (int i = 0; i < 300; ++i) more += (i ? ", k" : "k") + std::to_string(i % 257) + ": " + std::to_string(i);
        v.push_back(more + "}\n");
        for (const char* f : {"templates/latch.yaml", "templates/node_star.yaml", "examples/latch.yaml",
                              "examples/sequence_star.yaml", "../../shared/examples/abtm/flight_test.yaml",
                              "../../shared/examples/abtm/flight_input.yaml", "../../shared/examples/abtm/test_template_parser.yaml"}) {
            std::ifstream in(std::string(TREEPLATE_RESOURCES) + "/" + f, std::ios::binary);
            std::ostringstream ss;
            ss << in.rdbuf();
            if (!ss.str().empty()) v.push_back(ss.str());
        }
        return v;
    }();
    return texts;
}

// The character written at a 1-based line and column of `text` (columns count bytes, after a BOM).
int charAt(const std::string& text, int line, int column) {
    std::size_t pos = text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
    for (int l = 1; l < line; ++l) {
        pos = text.find('\n', pos);
        if (pos == std::string::npos) return -1;
        ++pos;
    }
    pos += static_cast<std::size_t>(column - 1);
    return pos < text.size() ? static_cast<unsigned char>(text[pos]) : -1;
}

// Every non-space character of every scalar is located where it is written (an escaped one: at its
// backslash). Returns "" or the first problem.
std::string checkPositions(const std::string& text, const Value& v, const std::string& path) {
    if (v.isScalar()) {
        const std::string& s = v.text();
        for (std::size_t i = 0; i < s.size(); ++i) {
            const char c = s[i];
            if (c == ' ' || c == '\t' || c == '\n' || c == '\r') continue;
            SourceLoc l = v.locate(static_cast<int>(i));
            const int at = charAt(text, l.line, l.column);
            if (at != static_cast<unsigned char>(c) && at != '\\')
                return path + ": character " + std::to_string(i) + " `" + std::string(1, c) +
                       "` located at " + where(l) + " where `" + std::string(1, static_cast<char>(at)) +
                       "` is written";
        }
    }
    for (std::size_t i = 0; i < v.items().size(); ++i)
        if (std::string d = checkPositions(text, v.items()[i], path + "[" + std::to_string(i) + "]");
            !d.empty())
            return d;
    for (const auto& e : v.entries())
        if (std::string d = checkPositions(text, e.value, path + "." + e.key); !d.empty()) return d;
    return {};
}

} // namespace

class TestYamlReader : public QObject {
    Q_OBJECT

  private slots:
    void sameAsNodeTree_data();
    void sameAsNodeTree();
    void sameAsNodeTreeAfterRandomEdits();
    void aliasesCopyTheAnchoredNode();
    void recursiveAliasIsAnError();
    void charactersAreWhereTheyAreWritten_data();
    void charactersAreWhereTheyAreWritten();
    void plainScalarsCarryNoMap();
    void substitutionKeepsTemplatePositions();
};

void TestYamlReader::sameAsNodeTree_data() {
    QTest::addColumn<QByteArray>("text");
    int k = 0;
    for (const auto& t : corpus()) QTest::newRow(std::to_string(k++).c_str()) << QByteArray::fromStdString(t);
}

void TestYamlReader::sameAsNodeTree() {
    QFETCH(QByteArray, text);
    const std::string d = compareWithReference(text.toStdString());
    QVERIFY2(d.empty(), d.c_str());
}

// Random edits (a fixed seed, so a failure reproduces). No `*` in the alphabet: the node tree of a recursive
// alias is a cycle that the reference conversion would follow forever.
void TestYamlReader::sameAsNodeTreeAfterRandomEdits() {
    std::mt19937 rng(20240611);
    const std::string alphabet = "{}[]:,-?~&!|>#'\" \n\t\\abcxyz019_.";
    int compared = 0;
    for (const std::string& base : corpus()) {
        if (base.find('*') != std::string::npos) continue;
        for (int k = 0; k < 150; ++k) {
            std::string text = base;
            const int edits = 1 + static_cast<int>(rng() % 4);
            for (int e = 0; e < edits && !text.empty(); ++e) {
                const std::size_t at = rng() % text.size();
                const char ch = alphabet[rng() % alphabet.size()];
                switch (rng() % 3) {
                case 0:
                    text[at] = ch;
                    break;
                case 1:
                    text.insert(text.begin() + static_cast<std::ptrdiff_t>(at), ch);
                    break;
                default:
                    text.erase(at, 1);
                    break;
                }
            }
            const std::string d = compareWithReference(text);
            QVERIFY2(d.empty(), (d + "\nin:\n" + text).c_str());
            // And every character is where it is written, whatever the edit made of the scalars.
            tp::Diagnostics diags;
            if (std::optional<Value> v = tp::readYaml(text, "in.yaml", diags)) {
                const std::string p = checkPositions(text, *v, "$");
                QVERIFY2(p.empty(), (p + "\nin:\n" + text).c_str());
            }
            ++compared;
        }
    }
    QVERIFY(compared > 1000);
}

// An alias is a copy of the anchored node, with the anchored node's locations (as yaml-cpp's node tree,
// which shares the node).
void TestYamlReader::aliasesCopyTheAnchoredNode() {
    // (`*y` undefined: the same syntax error for both.)
    for (const char* text :
         {"a: &x {k: 1, l: [2, \"3\"]}\nb: *x\nc: [*x, *y]\n",
          "a: &x {k: 1, l: [2, \"3\"]}\nb: *x\nc: &y s\nd: [*x, *y]\n*y : key from an alias\n"}) {
        const std::string d = compareWithReference(text);
        QVERIFY2(d.empty(), d.c_str());
    }
    tp::Diagnostics diags;
    std::optional<Value> v = tp::readYaml("a: &x {k: 1}\nb: *x\n", "in.yaml", diags);
    QVERIFY(v && diags.empty());
    QVERIFY(*v->find("b") == *v->find("a"));
    QCOMPARE(v->find("b")->find("k")->loc.line, 1);
}

// `&a [*a]` would be a node inside itself: an error at the alias, not an endless tree.
void TestYamlReader::recursiveAliasIsAnError() {
    tp::Diagnostics diags;
    std::optional<Value> v = tp::readYaml("a: &x [1, *x]\nb: &y {k: *y}\n", "in.yaml", diags);
    QVERIFY(v);
    QCOMPARE(diags.errorCount(), 2);
    QCOMPARE(QString::fromStdString(diags.all()[0].format()),
             QStringLiteral("in.yaml:1:11: error: an alias cannot refer to a node that contains it"));
    QCOMPARE(QString::fromStdString(diags.all()[1].format()),
             QStringLiteral("in.yaml:2:11: error: an alias cannot refer to a node that contains it"));
    QVERIFY(v->find("a")->items()[1].isNull());
}

void TestYamlReader::charactersAreWhereTheyAreWritten_data() {
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<bool>("valid"); // the corpus has syntax errors too: nothing to locate there
    int k = 0;
    for (const auto& t : corpus())
        QTest::newRow(std::to_string(k++).c_str()) << QByteArray::fromStdString(t) << false;
    QTest::newRow("escapes") << QByteArray(
                                    "a: \"\\t\\x41\\u00e9\\U0001F600\\\\\\\"\\/\\N\\_\\L\\P\\e\\0 end\"\n")
                             << true;
    QTest::newRow("quoted over lines")
        << QByteArray("a: \"one\n\n   two \\\n   three\"\nb: 'x\n\n  y '' z'\n") << true;
    QTest::newRow("tag and anchor") << QByteArray("a: !!str &n\n  x = 1\nb: &m !t \"q\\tr\"\n") << true;
    QTest::newRow("block header") << QByteArray("a: |2-  # c\n    x\n     y\nb: >+\n\n  p\n  q\n\n\n")
                                  << true;
    QTest::newRow("CRLF") << QByteArray("a: x\r\n  y\r\nb: |\r\n  p\r\n  q\r\n") << true;
    QTest::newRow("BOM") << QByteArray("\xEF\xBB\xBF"
                                       "a: x\n  y\n")
                         << true;
}

void TestYamlReader::charactersAreWhereTheyAreWritten() {
    QFETCH(QByteArray, text);
    QFETCH(bool, valid);
    const std::string t = text.toStdString();
    tp::Diagnostics diags;
    std::optional<Value> v = tp::readYaml(t, "in.yaml", diags);
    if (!valid && !v) return;
    QVERIFY2(v, diags.formatAll().c_str());
    const std::string p = checkPositions(t, *v, "$");
    QVERIFY2(p.empty(), p.c_str());
}

// Scalars written as they read (plain on one line, quoted without escapes) need no map; the rest have one.
void TestYamlReader::plainScalarsCarryNoMap() {
    tp::Diagnostics diags;
    std::optional<Value> v = tp::readYaml(
        "a: plain text\nb: \"quoted\"\nc: 'single'\nd: \"tab\\t\"\ne: 'it''s'\nf: |\n  x\ng: two\n  lines\n",
        "in.yaml", diags);
    QVERIFY(v && diags.empty());
    for (const char* k : {"a", "b", "c"}) QVERIFY2(v->find(k)->textMap().empty(), k);
    for (const char* k : {"d", "e", "f", "g"}) QVERIFY2(!v->find(k)->textMap().empty(), k);
    // Just past the end: after the last character.
    QCOMPARE(where(v->find("b")->locate(6)), std::string("2:11"));
    QCOMPARE(where(v->find("g")->locate(9)), std::string("9:8"));
}

// After a substitution, a character copied from the template is where the template has it; a character of
// an argument's text is at its `$arg`, and `~`'s prefix at the `~`.
void TestYamlReader::substitutionKeepsTemplatePositions() {
    const std::string text = "S: __STATE__$child = 1 & ~flag\nB: >-\n  $child\n  & x = ~y\n";
    tp::Diagnostics diags;
    std::optional<Value> v = tp::readYaml(text, "in.yaml", diags);
    QVERIFY(v && diags.empty());
    tp::Substitution sub("inst");
    sub.set("child", Value::scalar("averyveryverylongname"));
    for (const char* key : {"S", "B"}) {
        const Value& in = *v->find(key);
        const Value out = sub.value(in, diags);
        QVERIFY(!out.textMap().empty());
        QVERIFY(out == Value::scalar(out.text())); // equality ignores the map
        const std::string& s = out.text();
        const std::string& t = in.text();
        // Walk both texts: equal runs are copied; `$child` and `~` are replaced.
        std::size_t i = 0, j = 0;
        while (i < s.size() && j < t.size()) {
            if (t.compare(j, 6, "$child") == 0) {
                for (std::size_t k = 0; k < 21; ++k)
                    QCOMPARE(where(out.locate(static_cast<int>(i + k))),
                             where(in.locate(static_cast<int>(j))));
                i += 21;
                j += 6;
            } else if (t[j] == '~') {
                for (std::size_t k = 0; k < 6; ++k) // `_inst_`
                    QCOMPARE(where(out.locate(static_cast<int>(i + k))),
                             where(in.locate(static_cast<int>(j))));
                i += 6;
                j += 1;
            } else {
                QCOMPARE(s[i], t[j]);
                QCOMPARE(where(out.locate(static_cast<int>(i))), where(in.locate(static_cast<int>(j))));
                ++i;
                ++j;
            }
        }
        QCOMPARE(i, s.size());
        QCOMPARE(j, t.size());
        QCOMPARE(where(out.locate(static_cast<int>(s.size()))), where(in.locate(static_cast<int>(t.size()))));
    }
    // Substituted twice (an argument passed on to an inner template): still the outer template's places.
    const Value once = sub.value(*v->find("B"), diags);
    tp::Substitution inner("in2");
    inner.set("zz", Value::scalar("q"));
    Value copy = once;
    copy.setText(once.text() + " $zz", once.textMap());
    const Value twice = inner.value(copy, diags);
    QCOMPARE(where(twice.locate(0)), where(v->find("B")->locate(0)));
    QCOMPARE(where(twice.locate(static_cast<int>(once.text().size()) - 1)), std::string("4:10"));
    QVERIFY(diags.empty());
}

QTEST_GUILESS_MAIN(TestYamlReader)
#include "test_yaml_reader.moc"
