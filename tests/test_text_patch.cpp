// Structured edits as patches of the text (core patchScalars): when an edit changes only scalars, just the
// places that hold them are rewritten and every other byte stays; the patched text reads as the edited
// document. Anything else is not a patch (nullopt) and the caller writes the canonical style.
#include "document_edit.h"
#include "document_io.h"
#include "text_patch.h"

#include <QtTest>

#include <sstream>

using namespace tp;

namespace {

Document read(const std::string& text) {
    Diagnostics d;
    std::optional<Document> doc = parseDocument(text, "/tmp/patch.yaml", d);
    return doc ? *doc : Document{};
}

std::vector<std::string> lines(const std::string& s) {
    std::vector<std::string> out;
    std::istringstream in(s);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

// The line numbers (0-based) where `a` and `b` differ; both have the same number of lines.
std::vector<std::size_t> changedLines(const std::string& a, const std::string& b) {
    const auto x = lines(a), y = lines(b);
    std::vector<std::size_t> out;
    if (x.size() != y.size()) return {std::size_t(-1)};
    for (std::size_t i = 0; i < x.size(); ++i)
        if (x[i] != y[i]) out.push_back(i);
    return out;
}

const char* kCommented = R"(# A hand-written file: comments everywhere, both styles, quotes.
templates:
  # a latch of our own
  gate:
    args: {required: [child]}   # one argument
    nodes:
      $name: {type: skipper, children: [~mask, $child]}
      ~mask:
        type: condition      # block style here
        S: "__STATE__$child = SUCCESS"
        R: default
    children: [$child]

nodes:
  root:   # the root
    type: sequence
    children: [check, 'g']
  # the check, commented above
  check: {type: condition, S: x > 1, R: default}   # and at the end

  g: {type: t/gate, child: after}
  after:
    type: condition
    S: '__STATE__check = SUCCESS'
    R: default
samples: [{x: 0}, {x: 2}]   # flow samples
)";

} // namespace

class TestTextPatch : public QObject {
    Q_OBJECT
  private slots:
    void renameChangesOnlyTheLinesOfTheName();
    void renameKeepsEveryCommentAndStyle();
    void renameTemplateKeepsTheRest();
    void patchedTextReadsAsTheEditedDocument();
    void structuralEditsAreNotPatches();
    void aBlockScalarIsNotPatched();
};

void TestTextPatch::renameChangesOnlyTheLinesOfTheName() {
    const std::string text = "templates:\n  latch:   # remembers\n    args: {required: [child]}\n"
                             "    nodes:\n      $name: {type: skipper, children: [~mask, $child]}\n"
                             "      ~mask: {type: condition, S: __STATE__$child = SUCCESS, R: default}\n"
                             "    children: [$child]\nnodes:\n  example: {type: t/latch, child: c}\n"
                             "  c: {type: condition, S: x = 1, F: x = 2, R: default}\n";
    const Document before = read(text);
    Document after = before;
    QVERIFY(renameNode(after, "c", "ready"));
    const std::optional<std::string> p = patchScalars(text, before, after);
    QVERIFY(p);
    QCOMPARE(changedLines(text, *p), (std::vector<std::size_t>{8, 9}));
    QVERIFY(p->find("  example: {type: t/latch, child: ready}\n") != std::string::npos);
    QVERIFY(p->find("  ready: {type: condition, S: x = 1, F: x = 2, R: default}\n") != std::string::npos);
    QVERIFY(p->find("# remembers") != std::string::npos);
}

void TestTextPatch::renameKeepsEveryCommentAndStyle() {
    const std::string text = kCommented;
    const Document before = read(text);
    Document after = before;
    QVERIFY(renameNode(after, "check", "ready_check"));
    const std::optional<std::string> p = patchScalars(text, before, after);
    QVERIFY(p);
    // The name's key, its reference in root's children and `__STATE__check` (single-quoted, kept so).
    QCOMPARE(changedLines(text, *p), (std::vector<std::size_t>{16, 18, 23}));
    QVERIFY(p->find("    S: '__STATE__ready_check = SUCCESS'\n") != std::string::npos);
    QVERIFY(p->find("  ready_check: {type: condition, S: x > 1, R: default}   # and at the end\n") !=
            std::string::npos);
    for (const char* comment :
         {"# A hand-written file", "# a latch of our own", "# one argument", "# block style here",
          "# the root", "# the check, commented above", "# and at the end", "# flow samples"})
        QVERIFY2(p->find(comment) != std::string::npos, comment);
    // 'g' keeps its quotes although nothing changed there, and the blank line stays.
    QVERIFY(p->find("children: [ready_check, 'g']") != std::string::npos);
    QVERIFY(p->find("\n\n  g: {type: t/gate") != std::string::npos);
}

void TestTextPatch::renameTemplateKeepsTheRest() {
    const std::string text = kCommented;
    const Document before = read(text);
    Document after = before;
    QVERIFY(renameTemplate(after, "gate", "latch2"));
    const std::optional<std::string> p = patchScalars(text, before, after);
    QVERIFY(p);
    QCOMPARE(changedLines(text, *p), (std::vector<std::size_t>{3, 20}));
}

void TestTextPatch::patchedTextReadsAsTheEditedDocument() {
    const std::string text = kCommented;
    const Document before = read(text);
    for (const char* name : {"check", "after", "root", "g"}) {
        Document after = before;
        std::string why;
        if (!renameNode(after, name, std::string(name) + "_x", &why)) continue; // the root may refuse
        const std::optional<std::string> p = patchScalars(text, before, after);
        QVERIFY2(p, name);
        QVERIFY2(read(*p) == after, name);
        QVERIFY2(lines(*p).size() == lines(text).size(), name);
    }
}

void TestTextPatch::structuralEditsAreNotPatches() {
    const std::string text = kCommented;
    const Document before = read(text);
    Document after = before;
    std::string why;
    QVERIFY(deleteSubtree(after, "check", &why) || !why.empty());
    if (!(after == before)) QVERIFY(!patchScalars(text, before, after));
    Document added = before;
    added.nodes.push_back(before.nodes.back());
    added.nodes.back().name = "extra";
    QVERIFY(!patchScalars(text, before, added));
    QVERIFY(patchScalars(text, before, before) == text); // nothing changed: the same bytes
}

void TestTextPatch::aBlockScalarIsNotPatched() {
    const std::string text = "nodes:\n  a: {type: sequence, children: [b]}\n  b:\n    type: action\n"
                             "    expr: |\n      __STATE__a = 1\n";
    const Document before = read(text);
    Document after = before;
    QVERIFY(renameNode(after, "a", "top"));
    QVERIFY(!patchScalars(text, before, after)); // the block scalar holds __STATE__a
}

QTEST_MAIN(TestTextPatch)
#include "test_text_patch.moc"
