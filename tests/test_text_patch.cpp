// Structured edits as patches of the text (core patchDocument): only the places that hold what changed are
// rewritten and every other byte stays; the patched text reads as the edited document. Renames change the
// places of the names; deletions take their comments along; additions take the style of their neighbours.
#include "document_edit.h"
#include "document_io.h"
#include "text_patch.h"
#include "yaml_reader.h"

#include <QtTest>

#include <functional>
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
    void nothingChangedIsTheSameBytes();
    void deleteTakesItsCommentsAlong();
    void addChildAmongFlowSiblings();
    void addChildAmongBlockSiblings();
    void insertParentAndMove();
    void fieldsAddedAndRemoved();
    void crlfLinesStaySo();
    void addUnderTheLastNodeWithABlockList();
    void aBlockScalarKeepsItsStyle();
    void scalarsOverLinesAreRewrittenInPlace();
    void aBlockScalarReplacedKeepsTheLinesAround();
    void flowValuesAmongFlowNeighbours();
    void movedItemsTakeTheirComments();
    void movedEntriesTakeTheirComments();
    void flowMapOverLinesGetsLines();
    void newSectionAfterTheFileHeader();
    void emptiedBlockListKeepsTheKeyComment();
    void pastedNodesKeepTheirLines();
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
    const std::optional<std::string> p = patchDocument(text, before, after);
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
    const std::optional<std::string> p = patchDocument(text, before, after);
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
    const std::optional<std::string> p = patchDocument(text, before, after);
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
        const std::optional<std::string> p = patchDocument(text, before, after);
        QVERIFY2(p, name);
        QVERIFY2(read(*p) == after, name);
        QVERIFY2(lines(*p).size() == lines(text).size(), name);
    }
}

void TestTextPatch::nothingChangedIsTheSameBytes() {
    const std::string text = kCommented;
    const Document before = read(text);
    QVERIFY(patchDocument(text, before, before) == text);
}

// The patch of `edit` applied to `text`: it exists and reads as the edited document.
std::string patched(const std::string& text, const std::function<bool(Document&)>& edit) {
    const Document before = read(text);
    Document after = before;
    if (!edit(after)) {
        qWarning("the edit was refused");
        return {};
    }
    const std::optional<std::string> p = patchDocument(text, before, after);
    if (!p) {
        qWarning("no patch");
        return {};
    }
    if (!(read(*p) == after)) {
        qWarning("%s", ("the patch does not read as the edit:\n" + *p).c_str());
        return {};
    }
    return *p;
}

void TestTextPatch::deleteTakesItsCommentsAlong() {
    const std::string p = patched(kCommented, [](Document& d) { return deleteSubtree(d, "check"); });
    QVERIFY(!p.empty());
    QVERIFY(p.find("# the check, commented above") == std::string::npos);
    QVERIFY(p.find("# and at the end") == std::string::npos);
    QVERIFY(p.find("    children: ['g']\n") != std::string::npos); // the quotes of 'g' stay
    for (const char* comment : {"# A hand-written file", "# a latch of our own", "# one argument",
                                "# block style here", "# the root", "# flow samples"})
        QVERIFY2(p.find(comment) != std::string::npos, comment);
    // Only the lines of `check` went, and the children line changed.
    const auto a = lines(kCommented), b = lines(p);
    QCOMPARE(b.size(), a.size() - 2); // the comment and the declaration
}

void TestTextPatch::addChildAmongFlowSiblings() {
    const std::string p = patched(
        kCommented, [](Document& d) { return addNode(d.nodes, newNode("probe", "condition"), "root", -1); });
    QVERIFY(!p.empty());
    QVERIFY(p.find("    children: [check, 'g', probe]\n") != std::string::npos);
    // The new declaration goes after the last of root's subtree (`after`), in block style like it.
    QVERIFY(p.find("    R: default\n  probe:\n    type: condition\n    S: default\nsamples:") !=
            std::string::npos);
    const auto a = lines(kCommented), b = lines(p);
    QCOMPARE(b.size(), a.size() + 3);
}

void TestTextPatch::addChildAmongBlockSiblings() {
    const std::string text = "nodes:\n"
                             "    # root\n"
                             "    root:\n"
                             "        type: sequence\n"
                             "        children:\n"
                             "        - a   # first\n"
                             "    a:\n"
                             "        type: action\n"
                             "        assign: {x: 1}\n";
    const std::string p =
        patched(text, [](Document& d) { return addNode(d.nodes, newNode("b", "action"), "root"); });
    QVERIFY(!p.empty());
    QCOMPARE(p, std::string("nodes:\n"
                            "    # root\n"
                            "    root:\n"
                            "        type: sequence\n"
                            "        children:\n"
                            "        - a   # first\n"
                            "        - b\n"
                            "    a:\n"
                            "        type: action\n"
                            "        assign: {x: 1}\n"
                            "    b:\n"
                            "        type: action\n"
                            "        assign: {}\n"));
}

void TestTextPatch::insertParentAndMove() {
    const std::string p1 = patched(kCommented, [](Document& d) {
        NodeDecl sel = newNode("either", "selector");
        sel.body.remove("children");
        return insertParent(d, "check", sel);
    });
    QVERIFY(!p1.empty());
    QVERIFY(p1.find("children: [either, 'g']") != std::string::npos);
    QVERIFY(p1.find("# the check, commented above") != std::string::npos);
    const std::string p2 =
        patched(kCommented, [](Document& d) { return moveAmongSiblings(d.nodes, "check", 1); });
    QVERIFY(!p2.empty());
    QVERIFY(p2.find("children: ['g', check]") != std::string::npos);
    QCOMPARE(lines(p2).size(), lines(kCommented).size());
}

void TestTextPatch::fieldsAddedAndRemoved() {
    // A new key in a flow map goes in flow; a key removed from a block map takes its line.
    const std::string p = patched(kCommented, [](Document& d) {
        return setField(d.nodes, "check", "F", Value::scalar("x < 0")) && removeField(d.nodes, "after", "R");
    });
    QVERIFY(!p.empty());
    QVERIFY(p.find("  check: {type: condition, S: x > 1, R: default, F: x < 0}   # and at the end\n") !=
            std::string::npos);
    QVERIFY(p.find("    S: '__STATE__check = SUCCESS'\nsamples:") != std::string::npos);
    QCOMPARE(lines(p).size(), lines(kCommented).size() - 1);
}

void TestTextPatch::addUnderTheLastNodeWithABlockList() {
    // Both insertions fall at the end of the file: the item, then the declaration.
    const std::string text = "# my tree\nnodes:\n  a: {type: action, assign: {x: 1}}  # leaf\n  root:\n"
                             "    type: sequence\n    children:\n    - a\n";
    const std::string p =
        patched(text, [](Document& d) { return addNode(d.nodes, newNode("b", "action"), "root"); });
    QCOMPARE(p, text + "    - b\n  b:\n    type: action\n    assign: {}\n");
}

void TestTextPatch::crlfLinesStaySo() {
    std::string text;
    for (const std::string& l : lines(kCommented)) text += l + "\r\n";
    const std::string p =
        patched(text, [](Document& d) { return addNode(d.nodes, newNode("b", "action"), "root"); });
    QVERIFY(!p.empty());
    std::size_t bare = 0;
    for (std::size_t i = 0; i < p.size(); ++i) bare += p[i] == '\n' && (i == 0 || p[i - 1] != '\r');
    QCOMPARE(bare, std::size_t(0));
}

void TestTextPatch::aBlockScalarKeepsItsStyle() {
    const std::string text = "nodes:\n  a: {type: sequence, children: [b]}\n  b:\n    type: action\n"
                             "    expr: |\n      __STATE__a = 1\n";
    const Document before = read(text);
    Document after = before;
    QVERIFY(renameNode(after, "a", "top"));
    // The block scalar that holds __STATE__a is rewritten in place, a literal one still, the line of the
    // name only.
    const std::optional<std::string> p = patchDocument(text, before, after);
    QVERIFY(p);
    QVERIFY(read(*p) == after);
    QCOMPARE(*p, std::string("nodes:\n  top: {type: sequence, children: [b]}\n  b:\n    type: action\n"
                             "    expr: |\n      __STATE__top = 1\n"));
}

void TestTextPatch::scalarsOverLinesAreRewrittenInPlace() {
    // Literal, folded and plain scalars over lines: only the line that holds the name changes.
    const std::string text = "nodes:\n  top: {type: sequence, children: [a, b, c]}\n"
                             "  a:\n    type: action   # literal\n    expr: |-\n      x = 1;\n"
                             "      if (__STATE__top == 1) x = 2;\n"
                             "  b:\n    type: condition\n    expr: >\n      x > 0 &&\n"
                             "      __STATE__top == 0\n    true_state: S\n"
                             "  c:\n    type: condition\n    expr:\n      x > 1 &&\n      __STATE__top == 0\n"
                             "    true_state: S\n";
    const Document before = read(text);
    Document after = before;
    QVERIFY(renameNode(after, "top", "root"));
    const std::optional<std::string> p = patchDocument(text, before, after);
    QVERIFY(p);
    QVERIFY(read(*p) == after);
    QCOMPARE(changedLines(text, *p), (std::vector<std::size_t>{1, 6, 11, 17}));
}

void TestTextPatch::aBlockScalarReplacedKeepsTheLinesAround() {
    const std::string text = "nodes:\n  c:\n    type: condition   # kept\n    expr: >\n      x > 0\n"
                             "      && y > 0\n    true_state: S\n";
    const std::string p =
        patched(text, [](Document& d) { return setField(d.nodes, "c", "expr", Value::scalar("x > 2")); });
    QCOMPARE(p,
             std::string("nodes:\n  c:\n    type: condition   # kept\n    expr: x > 2\n    true_state: S\n"));
    // A comment after the header stays where it was.
    const std::string commented = "nodes:\n  c:\n    type: condition\n    expr: >   # folded\n      x > 0\n"
                                  "      && y > 0\n    true_state: S\n";
    const std::string q = patched(
        commented, [](Document& d) { return setField(d.nodes, "c", "expr", Value::scalar("x > 2")); });
    QCOMPARE(
        q, std::string("nodes:\n  c:\n    type: condition\n    expr: x > 2   # folded\n    true_state: S\n"));
}

void TestTextPatch::flowValuesAmongFlowNeighbours() {
    // One space after the key, as the neighbours have it.
    const std::string p = patched(kCommented, [](Document& d) {
        NodeDecl sel = newNode("either", "selector");
        sel.body.remove("children");
        return insertParent(d, "g", sel);
    });
    QVERIFY(p.find("\n  either: {type: selector, children: [g]}\n") != std::string::npos);
}

void TestTextPatch::movedItemsTakeTheirComments() {
    const std::string text =
        "nodes:\n  r:\n    type: sequence\n    children:\n    # first\n    - a   # A\n"
        "    - 'b'   # B\n  a: {type: condition, S: default}\n  b: {type: condition, S: default}\n";
    const std::string p = patched(text, [](Document& d) { return moveAmongSiblings(d.nodes, "a", 1); });
    QCOMPARE(p, std::string("nodes:\n  r:\n    type: sequence\n    children:\n    - 'b'   # B\n    # first\n"
                            "    - a   # A\n  a: {type: condition, S: default}\n"
                            "  b: {type: condition, S: default}\n"));
    // In flow, the moved item keeps its quotes.
    const std::string q =
        patched(kCommented, [](Document& d) { return moveAmongSiblings(d.nodes, "g", -1); });
    QVERIFY(q.find("children: ['g', check]") != std::string::npos);
}

void TestTextPatch::movedEntriesTakeTheirComments() {
    const std::string text =
        "nodes:\n  c:\n    # the condition\n    S: x > 1   # when\n    type: condition\n";
    const std::string p = patched(text, [](Document& d) {
        Value& body = d.nodes[0].body;
        std::swap(body.entries()[0], body.entries()[1]);
        return true;
    });
    QCOMPARE(p,
             std::string("nodes:\n  c:\n    type: condition\n    # the condition\n    S: x > 1   # when\n"));
}

void TestTextPatch::flowMapOverLinesGetsLines() {
    const std::string text =
        "nodes: {\n  r: {type: sequence, children: [a, b]},   # the root\n"
        "  a: {type: condition, S: default},\n  b: {type: condition, S: default}   # last\n}\n";
    const std::string added =
        patched(text, [](Document& d) { return addNode(d.nodes, newNode("c", "action"), ""); });
    QCOMPARE(added, std::string("nodes: {\n  r: {type: sequence, children: [a, b]},   # the root\n"
                                "  a: {type: condition, S: default},\n"
                                "  b: {type: condition, S: default},   # last\n"
                                "  c: {type: action, assign: {}}\n}\n"));
    const std::string removed = patched(text, [](Document& d) { return deleteSubtree(d, "b"); });
    QCOMPARE(removed, std::string("nodes: {\n  r: {type: sequence, children: [a]},   # the root\n"
                                  "  a: {type: condition, S: default}\n}\n"));
}

void TestTextPatch::newSectionAfterTheFileHeader() {
    const std::string text = "# The file's header.\nnodes:\n  a: {type: condition, S: default}\n";
    const std::string p = patched(text, [](Document& d) {
        Value v = Value::map();
        v.set("x", Value::scalar("0"));
        d.vars = v;
        d.sectionOrder.insert(d.sectionOrder.begin(), "vars");
        return true;
    });
    QVERIFY2(p.starts_with("# The file's header.\nvars:"), p.c_str());
}

void TestTextPatch::emptiedBlockListKeepsTheKeyComment() {
    const std::string text = "nodes:\n  r:\n    type: sequence\n    children:   # one\n      - a\n"
                             "  a: {type: condition, S: default}\n";
    const std::string p = patched(text, [](Document& d) { return moveNode(d, "a", "", -1); });
    QCOMPARE(p, std::string("nodes:\n  r:\n    type: sequence\n    children: []   # one\n"
                            "  a: {type: condition, S: default}\n"));
}

void TestTextPatch::pastedNodesKeepTheirLines() {
    // What a paste makes: the pasted declarations keep their places in the pasted text, renamed where taken.
    const std::string text = "nodes:\n  root: {type: sequence, children: [go]}   # the mission\n"
                             "  go: {type: action, assign: {y: 1}}\n";
    const std::string pasted = "# checks x\ncheck: {type: sequence, children: [go]}   # positive\n"
                               "go:\n  type: action   # the copy\n  assign: {y: 2}\n";
    Diagnostics d;
    const std::optional<Value> top = readYaml(pasted, "<clipboard>", d);
    QVERIFY(top);
    const Document before = read(text);
    Document after = before;
    for (const Value::Entry& e : top->entries()) after.nodes.push_back({e.key, e.keyLoc, e.value});
    after.nodes[2].body.find("children")->items()[0].setText("go_2");
    after.nodes[3].name = "go_2";
    after.nodes[0].body.find("children")->push(Value::scalar("check"));
    const std::optional<std::string> p = patchDocument(text, before, after, &pasted);
    QVERIFY(p);
    QVERIFY(read(*p) == after);
    QCOMPARE(*p, std::string("nodes:\n  root: {type: sequence, children: [go, check]}   # the mission\n"
                             "  go: {type: action, assign: {y: 1}}\n") +
                     "  # checks x\n  check: {type: sequence, children: [go_2]}   # positive\n"
                     "  go_2:\n    type: action   # the copy\n    assign: {y: 2}\n");
    // Without the pasted text they are written anew.
    const std::optional<std::string> q = patchDocument(text, before, after);
    QVERIFY(q && q->find("# the copy") == std::string::npos && read(*q) == after);
}

QTEST_MAIN(TestTextPatch)
#include "test_text_patch.moc"
