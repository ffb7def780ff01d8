// The editor's structured operations (core/document_edit.h): the saved YAML after each one, refusals that
// leave the document untouched, reference propagation, clipboard, and make-template / inline that must run
// with the same trace as before.
#include "document_edit.h"
#include "document_io.h"
#include "engine_test_util.h"

#include <QtTest>

#include <map>

using namespace tp;
using namespace tp::test;

namespace {

std::string resource(const std::string& rel) {
    return std::string(TREEPLATE_RESOURCES) + "/" + rel;
}

Document parse(const std::string& yaml, const std::string& path = "test.yaml") {
    Diagnostics d;
    std::optional<Document> doc = parseDocument(yaml, path, d);
    if (!doc) qFatal("test document does not parse: %s", d.formatAll().c_str());
    return *doc;
}

Document load(const std::string& rel) {
    Diagnostics d;
    std::optional<Document> doc = loadDocumentFile(resource(rel), d);
    if (!doc) qFatal("cannot load %s: %s", rel.c_str(), d.formatAll().c_str());
    return *doc;
}

QString text(const std::string& s) {
    return QString::fromStdString(s);
}

// The saved document, from `nodes:` on (most tests only care about that part).
std::string nodesPart(const Document& d) {
    std::string s = saveDocument(d);
    if (s.rfind("nodes:", 0) == 0) return s;
    std::size_t at = s.find("\nnodes:");
    return at == std::string::npos ? s : s.substr(at + 1);
}

std::string mapped(const std::map<std::string, std::string>& rename, const std::string& name) {
    auto it = rename.find(name);
    return it == rename.end() ? name : it->second;
}

// Runs both documents tick by tick with their samples: every node of `before` (renamed through `rename`)
// must be in `after` with the same state and ticked the same way, and every memory slot (`__STATE__` slots
// renamed likewise) must hold the same value. Returns "" when they agree, else what differs.
std::string compareRuns(const Document& before, const Document& after,
                        const std::map<std::string, std::string>& rename = {}, int ticks = 12) {
    auto a = buildFromText(saveDocument(before), before.path);
    auto b = buildFromText(saveDocument(after), after.path.empty() ? before.path : after.path);
    if (!a->runnable()) return "before does not run: " + a->diags.formatAll();
    if (!b->runnable()) return "after does not run: " + b->diags.formatAll() + saveDocument(after);
    if (a->program.slotNames.size() != b->program.slotNames.size())
        return "slot counts differ: " + std::to_string(a->program.slotNames.size()) + " vs " +
               std::to_string(b->program.slotNames.size());
    std::vector<std::int32_t> slotMap;
    for (const auto& name : a->program.slotNames) {
        std::string other =
            name.rfind("__STATE__", 0) == 0 ? "__STATE__" + mapped(rename, name.substr(9)) : name;
        std::int32_t s = b->program.slot(other);
        if (s < 0) return "no slot " + other + " after";
        slotMap.push_back(s);
    }
    std::vector<int> nodeMap;
    for (const auto& n : a->tree.nodes) {
        int j = b->tree.find(mapped(rename, n.name));
        if (j < 0) return "no node " + mapped(rename, n.name) + " after";
        nodeMap.push_back(j);
    }
    if (b->tree.nodes[b->tree.root].name != mapped(rename, a->tree.nodes[a->tree.root].name))
        return "the root differs";
    Executor ea(a->program), eb(b->program);
    for (int t = 1; t <= ticks; ++t) {
        if (ea.tick() != eb.tick()) return "root state differs at tick " + std::to_string(t);
        for (std::size_t s = 0; s < slotMap.size(); ++s) {
            double va = ea.memory()[s], vb = eb.memory()[slotMap[s]];
            if (!(va == vb) && !(std::isnan(va) && std::isnan(vb)))
                return a->program.slotNames[s] + " differs at tick " + std::to_string(t);
        }
        for (std::size_t n = 0; n < nodeMap.size(); ++n)
            if (ea.tickedInLastTick(static_cast<int>(n)) != eb.tickedInLastTick(nodeMap[n]))
                return a->tree.nodes[n].name + " ticked differently at tick " + std::to_string(t);
    }
    return {};
}

std::vector<std::string> findChildrenRaw(const NodeList& list, const std::string& name) {
    for (const auto& n : list)
        if (n.name == name) return n.children();
    return {};
}

#define SAME_RUN(before, after, ...)                                                                         \
    do {                                                                                                     \
        const std::string diff_ = compareRuns(before, after __VA_OPT__(, ) __VA_ARGS__);                     \
        QVERIFY2(diff_.empty(), diff_.c_str());                                                              \
    } while (0)

// `call` (which may use `err`) must fail with a message and leave `doc` exactly as it was.
#define REFUSED(doc, call)                                                                                   \
    do {                                                                                                     \
        const std::string before_ = saveDocument(doc);                                                       \
        std::string err;                                                                                     \
        QVERIFY2(!(call), #call);                                                                            \
        QVERIFY2(!err.empty(), #call);                                                                       \
        QCOMPARE(text(saveDocument(doc)), text(before_));                                                    \
    } while (0)

#define DONE(call)                                                                                           \
    do {                                                                                                     \
        std::string err;                                                                                     \
        QVERIFY2((call), err.c_str());                                                                       \
    } while (0)

bool buildsCleanly(const Document& d, std::string* why = nullptr) {
    auto b = buildFromText(saveDocument(d), d.path);
    if (why) *why = b->diags.formatAll();
    return b->runnable() && !b->diags.hasErrors();
}

const char* kSmall = R"(vars: {x: 0}
nodes:
  root: {type: sequence, children: [a, b]}
  a: {type: condition, S: x = 1, R: default}
  b: {type: selector, children: [c, d]}
  c: {type: action, assign: {y: 1}}
  d: {type: condition, S: __STATE__c = SUCCESS, F: default}
samples: [{x: 0}, {x: 1}, {x: 0}]
)";

const char* kLatch = R"(templates:
  latch:
    args: {required: [child]}
    nodes:
      $name: {type: skipper, children: [~mask, $child]}
      ~mask: {type: condition, S: __STATE__$child = SUCCESS, F: __STATE__$child = FAILURE, R: default}
    children: [$child]
nodes:
  top: {type: sequence, children: [example, after]}
  example: {type: t/latch, child: c}
  c: {type: condition, S: x = 1, F: x = 2, R: default}
  after: {type: action, assign: {done: __STATE__example, masked: __STATE___example_mask}}
samples: [{x: 0}, {x: 0}, {x: 1}, {x: 2}, {x: 0}]
)";

} // namespace

class TestDocumentEdit : public QObject {
    Q_OBJECT
  private slots:
    void compareRunsSeesDifferences();
    void templateCollectionsRoundTrip();
    void queries();
    void uniqueNames();
    void newNodeDefaults();
    void addNodeUnderParent();
    void addNodeRefusals();
    void insertParentInTheMiddle();
    void insertParentAboveTheRoot();
    void insertTemplatedParent();
    void deleteSubtree();
    void deleteKeepChildren();
    void deleteKeepChildrenOfTheRoot();
    void moveNode();
    void moveRootUnderUnattachedNode();
    void moveAmongSiblings();
    void changeTypeAndFields();
    void renamePropagates();
    void renameRefusals();
    void renameInTemplate();
    void renameTemplate();
    void subtreeToYaml();
    void pasteWithClashes();
    void pasteRefusals();
    void pasteIntoTemplateCollection();
    void operationsOnTemplateCollections();
    void abtm2ParentFields();
    void makeTemplateSmall();
    void makeTemplateRunsTheSame();
    void makeTemplateFlightExample();
    void makeTemplateRefusals();
    void inlineLatch();
    void inlineSequenceStar();
    void inlineNestedAndVars();
    void inlineRefusals();
    void examplesStillLoadAfterEdits_data();
    void examplesStillLoadAfterEdits();
    void renameInTemplateRefusesWhatBreaksTheTree();
    void conditionStyleSwitchDecidesTheSame_data();
    void conditionStyleSwitchDecidesTheSame();
};

void TestDocumentEdit::compareRunsSeesDifferences() {
    // The helper every "same trace" check relies on must notice a change.
    Document a = parse(kSmall);
    QCOMPARE(text(compareRuns(a, a)), QString());
    Document b = a;
    b.nodes[1].body.set("S", Value::scalar("x = 0"));
    QVERIFY(!compareRuns(a, b).empty());
    Document c = a;
    QVERIFY(renameNode(c, "c", "c2"));
    QVERIFY(!compareRuns(a, c).empty()); // a name is missing without the mapping
    QCOMPARE(text(compareRuns(a, c, {{"c", "c2"}})), QString());
    Document d = a;
    d.vars.set("y", Value::scalar("5"));
    QVERIFY(!compareRuns(a, d).empty()); // a variable's value
}

void TestDocumentEdit::templateCollectionsRoundTrip() {
    Document doc = parse(kLatch);
    const std::string before = saveDocument(doc);
    TemplateDecl& t = doc.templates[0];
    NodeList nodes = templateNodes(t);
    QCOMPARE(nodes.size(), std::size_t(2));
    QCOMPARE(text(nodes[0].name), QString("$name"));
    QCOMPARE(text(nodes[1].name), QString("~mask"));
    QCOMPARE(childrenOf(nodes, "$name"), std::vector<std::string>{"~mask"}); // $child is not a node of it
    setTemplateNodes(t, nodes);
    QCOMPARE(text(saveDocument(doc)), text(before));
    // Key order is kept: `nodes` stays between `args` and `children`.
    std::vector<std::string> keys;
    for (const auto& e : t.body.entries()) keys.push_back(e.key);
    QCOMPARE(keys, (std::vector<std::string>{"args", "nodes", "children"}));
    // A template without `nodes` gets one.
    TemplateDecl empty;
    empty.name = "e";
    empty.body = Value::map();
    empty.body.set("args", Value::map());
    setTemplateNodes(empty, {newNode("$name", "action")});
    QCOMPARE(empty.body.entries().back().key, std::string("nodes"));
    QCOMPARE(templateNodes(empty).size(), std::size_t(1));
}

void TestDocumentEdit::queries() {
    Document doc = parse(kLatch);
    QCOMPARE(text(parentOf(doc.nodes, "example")), QString("top"));
    QCOMPARE(text(parentOf(doc.nodes, "c")), QString("example")); // a templated node's argument
    QCOMPARE(text(parentOf(doc.nodes, "top")), QString());
    QCOMPARE(text(parentOf(doc.nodes, "nobody")), QString());
    QCOMPARE(subtree(doc.nodes, "top"), (std::vector<std::string>{"top", "example", "c", "after"}));
    QCOMPARE(subtree(doc.nodes, "example"), (std::vector<std::string>{"example", "c"}));
    QVERIFY(subtree(doc.nodes, "nobody").empty());
    QCOMPARE(childrenOf(doc.nodes, "example"), std::vector<std::string>{"c"});
    QCOMPARE(text(rootOf(doc)), QString("top"));

    // Undeclared children and cycles don't break the queries.
    Document broken = parse("nodes:\n  a: {type: sequence, children: [b, ghost]}\n"
                            "  b: {type: sequence, children: [a]}\n");
    QCOMPARE(subtree(broken.nodes, "a"), (std::vector<std::string>{"a", "b"}));
    QCOMPARE(text(rootOf(broken)), QString());

    // Root designators, first match wins as in the expander.
    Document d = parse("common: {root_child: b}\nroot: a\nnodes:\n  a: {type: sequence, children: [b]}\n"
                       "  b: {type: action}\n");
    QCOMPARE(text(rootOf(d)), QString("b"));
    d = parse("root: b\nnodes:\n  a: {type: action}\n  b: {type: action}\n");
    QCOMPARE(text(rootOf(d)), QString("b"));
    d = parse("nodes:\n  a: {type: action, parent: b}\n  b: {type: sequence, parent: \"\", children: [a]}\n");
    QCOMPARE(text(rootOf(d)), QString("b"));
    d = parse("nodes:\n  a: {type: action}\n  b: {type: action}\n");
    QCOMPARE(text(rootOf(d)), QString());
}

void TestDocumentEdit::uniqueNames() {
    Document doc = parse(kLatch);
    QCOMPARE(text(uniqueName(doc, "fresh")), QString("fresh"));
    QCOMPARE(text(uniqueName(doc, "c")), QString("c_2"));
    QCOMPARE(text(uniqueName(doc, "~mask")), QString("~mask_2"));                 // a template's node
    QCOMPARE(text(uniqueName(doc, "_example_mask")), QString("_example_mask_2")); // made by the expansion
    // Given the expansion (as the app does), each candidate is looked up where takenNames would find it.
    const auto built = mustBuild(kLatch);
    for (const char* base : {"fresh", "c", "~mask", "_example_mask", "example", "node"})
        QCOMPARE(text(uniqueName(doc, built->tree, base)), text(uniqueName(doc, base)));
    doc.nodes.push_back(newNode("c_2", "action"));
    QCOMPARE(text(uniqueName(doc, built->tree, "c")), QString("c_3")); // c_2: only the document has it
    QCOMPARE(text(uniqueName(doc, "c")), QString("c_3"));
    QCOMPARE(text(uniqueName(doc, "c_2")), QString("c_3")); // continues from the number
    QCOMPARE(text(uniqueName(doc.nodes, "top")), QString("top_2"));
    QCOMPARE(text(uniqueName(doc.nodes, "_example_mask")), QString("_example_mask")); // the list only
    NodeList t = templateNodes(doc.templates[0]);
    QCOMPARE(text(uniqueName(t, "~mask")), QString("~mask_2"));
    QVERIFY(isValidNodeName("pose.x", false));
    QVERIFY(!isValidNodeName("2x", false));
    QVERIFY(!isValidNodeName("~x", false));
    QVERIFY(isValidNodeName("~x", true));
    QVERIFY(isValidNodeName("$name", true));
    QVERIFY(!isValidNodeName("a b", true));
    QVERIFY(!isValidNodeName("", true));
}

void TestDocumentEdit::newNodeDefaults() {
    Document doc = parse("nodes:\n  r: {type: sequence, children: []}\n");
    int i = 0;
    for (const char* type : {"sequence", "selector", "skipper", "parallel", "action", "condition"})
        DONE(addNode(doc.nodes, newNode("n" + std::to_string(i++), type), "r", -1, &err));
    QCOMPARE(text(nodesPart(doc)), QString(R"(nodes:
  r:
    type: sequence
    children: [n0, n1, n2, n3, n4, n5]
  n0:
    type: sequence
    children: []
  n1:
    type: selector
    children: []
  n2:
    type: skipper
    children: []
  n3:
    type: parallel
    children: []
  n4:
    type: action
    assign: {}
  n5:
    type: condition
    S: default
)"));
    // Leaves are valid at once; empty control nodes are reported until they get a child.
    Document leaves = parse("nodes:\n  r: {type: sequence, children: []}\n");
    REFUSED(leaves,
            addNode(leaves.nodes, NodeDecl{"a", {}, Value::scalar("ignored")}, "r", -1, &err)); // no type
    DONE(addNode(leaves.nodes, newNode("a", "action"), "r", -1, &err));
    DONE(addNode(leaves.nodes, newNode("c", "condition"), "r", 0, &err));
    std::string why;
    QVERIFY2(buildsCleanly(leaves, &why), why.c_str());
    auto b = buildFromText(saveDocument(doc), "t.yaml");
    QVERIFY(b->diags.formatAll().find("control node `n0` has no children") != std::string::npos);
    // A node given without its default fields gets them.
    NodeDecl bare{"z", {}, Value::map()};
    bare.body.set("type", Value::scalar("condition"));
    DONE(addNode(leaves.nodes, bare, "r", -1, &err));
    QCOMPARE(text(leaves.nodes.back().body.find("S")->text()), QString("default"));
}

void TestDocumentEdit::addNodeUnderParent() {
    Document doc = parse(kSmall);
    DONE(addNode(doc.nodes, newNode("e", "action"), "b", 1, &err));
    DONE(addNode(doc.nodes, newNode("loose", "condition"), "", 5, &err)); // top-level: index ignored
    QCOMPARE(text(nodesPart(doc)), QString(R"(nodes:
  root:
    type: sequence
    children: [a, b]
  a:
    type: condition
    S: x = 1
    R: default
  b:
    type: selector
    children: [c, e, d]
  c:
    type: action
    assign:
      y: 1
  d:
    type: condition
    S: __STATE__c = SUCCESS
    F: default
  e:
    type: action
    assign: {}
  loose:
    type: condition
    S: default

samples:
  - x: 0
  - x: 1
  - x: 0
)"));
    // A control node written with a scalar `children` gets a list.
    Document s = parse("nodes:\n  r: {type: sequence, children: a}\n  a: {type: action}\n");
    DONE(addNode(s.nodes, newNode("b", "action"), "r", -1, &err));
    QCOMPARE(s.nodes[0].children(), (std::vector<std::string>{"a", "b"}));
    // sequence_star's `children` list argument takes new children.
    Document star = load("examples/sequence_star.yaml");
    DONE(addNode(star.nodes, newNode("refuel", "action"), "mission", 1, &err));
    QCOMPARE(childrenOf(star.nodes, "mission"),
             (std::vector<std::string>{"take_off", "refuel", "fly_to_goal", "land"}));
    std::string why;
    QVERIFY2(buildsCleanly(star, &why), why.c_str());
}

void TestDocumentEdit::addNodeRefusals() {
    Document doc = parse(kLatch);
    REFUSED(doc, addNode(doc.nodes, newNode("c", "action"), "top", -1, &err));          // name taken
    REFUSED(doc, addNode(doc.nodes, newNode("n", "action"), "nobody", -1, &err));       // no parent
    REFUSED(doc, addNode(doc.nodes, newNode("n", "action"), "after", -1, &err));        // a leaf
    REFUSED(doc, addNode(doc.nodes, newNode("n", "action"), "example", -1, &err));      // no children list
    REFUSED(doc, addNode(doc.nodes, newNode("n", "action"), "top", 3, &err));           // index
    REFUSED(doc, addNode(doc.nodes, newNode("n", "action"), "top", -2, &err));          // index
    REFUSED(doc, addNode(doc.nodes, newNode("1n", "action"), "top", -1, &err));         // name
    REFUSED(doc, addNode(doc.nodes, newNode("n", "dance"), "top", -1, &err));           // type
    REFUSED(doc, addNode(doc.nodes, NodeDecl{"n", {}, Value::map()}, "top", -1, &err)); // no type
    NodeDecl withKids = newNode("n", "sequence");
    withKids.body.set("children", Value::list());
    withKids.body.find("children")->push(Value::scalar("c"));
    REFUSED(doc, addNode(doc.nodes, withKids, "", -1, &err));
    NodeDecl latch = newNode("l", "t/latch");
    latch.body.set("child", Value::scalar("after")); // names an existing node: insertParent's job
    REFUSED(doc, addNode(doc.nodes, latch, "top", -1, &err));
}

void TestDocumentEdit::insertParentInTheMiddle() {
    Document doc = parse(kSmall);
    DONE(insertParent(doc, "b", newNode("guard", "parallel"), &err));
    QCOMPARE(text(nodesPart(doc)), QString(R"(nodes:
  root:
    type: sequence
    children: [a, guard]
  a:
    type: condition
    S: x = 1
    R: default
  guard:
    type: parallel
    children: [b]
  b:
    type: selector
    children: [c, d]
  c:
    type: action
    assign:
      y: 1
  d:
    type: condition
    S: __STATE__c = SUCCESS
    F: default

samples:
  - x: 0
  - x: 1
  - x: 0
)"));
    QCOMPARE(subtree(doc.nodes, "guard"), (std::vector<std::string>{"guard", "b", "c", "d"}));
    std::string why;
    QVERIFY2(buildsCleanly(doc, &why), why.c_str());
    REFUSED(doc, insertParent(doc, "nobody", newNode("p", "sequence"), &err));
    REFUSED(doc, insertParent(doc, "a", newNode("b", "sequence"), &err)); // name taken
    REFUSED(doc, insertParent(doc, "a", newNode("p", "action"), &err));   // a leaf
    NodeDecl full = newNode("p", "sequence");
    full.body.find("children")->push(Value::scalar("c"));
    REFUSED(doc, insertParent(doc, "a", full, &err)); // must come empty
}

void TestDocumentEdit::insertParentAboveTheRoot() {
    // Implicit root: the new parent is the only top-level node.
    Document doc = parse(kSmall);
    DONE(insertParent(doc, "root", newNode("top", "selector"), &err));
    QCOMPARE(text(rootOf(doc)), QString("top"));
    QVERIFY(nodesPart(doc).rfind("nodes:\n  top:\n    type: selector\n    children: [root]\n  root:", 0) ==
            0);
    // `root:` and `common.root_child` follow.
    for (const char* head : {"root: main\n", "common: {root_child: main, parameters: {online: 1}}\n"}) {
        Document d =
            parse(std::string(head) + "nodes:\n  main: {type: sequence, children: [a]}\n"
                                      "  a: {type: action, assign: {x: 1}}\n  spare: {type: action}\n");
        DONE(insertParent(d, "main", newNode("wrap", "sequence"), &err));
        QCOMPARE(text(rootOf(d)), QString("wrap"));
        const std::string s = saveDocument(d);
        QVERIFY2(s.find("main") != std::string::npos && s.find("wrap") < s.find("nodes:"), s.c_str());
    }
    Document r = parse("root: main\nnodes:\n  main: {type: sequence, children: [a]}\n  a: {type: action}\n");
    DONE(insertParent(r, "main", newNode("wrap", "sequence"), &err));
    QCOMPARE(text(saveDocument(r)), QString(R"(root: wrap

nodes:
  wrap:
    type: sequence
    children: [main]
  main:
    type: sequence
    children: [a]
  a:
    type: action
)"));
    // The NodeList version leaves designators alone (a template's collection has none).
    Document l = parse("root: main\nnodes:\n  main: {type: sequence, children: [a]}\n  a: {type: action}\n");
    DONE(insertParent(l.nodes, "main", newNode("wrap", "sequence"), &err));
    QCOMPARE(text(l.root.text()), QString("main"));
}

void TestDocumentEdit::insertTemplatedParent() {
    Document doc = parse(kSmall);
    NodeDecl latch = newNode("remember_c", "t/latch");
    latch.body.set("child", Value::scalar("c"));
    DONE(insertParent(doc, "c", latch, &err));
    QCOMPARE(text(parentOf(doc.nodes, "c")), QString("remember_c"));
    QCOMPARE(childrenOf(doc.nodes, "b"), (std::vector<std::string>{"remember_c", "d"}));
    std::string why;
    QVERIFY2(buildsCleanly(doc, &why), why.c_str());
    NodeDecl wrong = newNode("l2", "t/latch");
    wrong.body.set("child", Value::scalar("d")); // does not name the node it goes above
    REFUSED(doc, insertParent(doc, "a", wrong, &err));
    NodeDecl none = newNode("l3", "t/latch");
    REFUSED(doc, insertParent(doc, "a", none, &err));
}

void TestDocumentEdit::deleteSubtree() {
    Document doc = parse(kSmall);
    DONE(tp::deleteSubtree(doc, "b", &err));
    QCOMPARE(text(nodesPart(doc)), QString(R"(nodes:
  root:
    type: sequence
    children: [a]
  a:
    type: condition
    S: x = 1
    R: default

samples:
  - x: 0
  - x: 1
  - x: 0
)"));
    // The root: `root:` goes too.
    Document r = parse("root: main\nnodes:\n  main: {type: sequence, children: [a]}\n  a: {type: action}\n"
                       "  other: {type: action}\n");
    DONE(tp::deleteSubtree(r, "main", &err));
    QCOMPARE(text(saveDocument(r)), QString("nodes:\n  other:\n    type: action\n"));
    Document c = parse("common: {root_child: main}\nnodes:\n  main: {type: sequence, children: [a]}\n"
                       "  a: {type: action}\n");
    DONE(tp::deleteSubtree(c, "main", &err));
    QVERIFY(c.common.isNull() && c.nodes.empty());
    // A scalar argument of a templated node: refused.
    Document l = parse(kLatch);
    REFUSED(l, tp::deleteSubtree(l, "c", &err));
    REFUSED(l, tp::deleteSubtree(l, "nobody", &err));
    DONE(tp::deleteSubtree(l, "example", &err)); // the templated node and its child
    QCOMPARE(subtree(l.nodes, "top"), (std::vector<std::string>{"top", "after"}));
    // A node listed by two parents (broken input) leaves no dangling item behind.
    Document two =
        parse("nodes:\n  a: {type: sequence, children: [x, y]}\n  y: {type: sequence, children: [x]}\n"
              "  x: {type: action}\n");
    DONE(tp::deleteSubtree(two.nodes, "x", &err));
    QCOMPARE(two.nodes[0].children(), std::vector<std::string>{"y"});
    QVERIFY(two.nodes[1].children().empty());
}

void TestDocumentEdit::deleteKeepChildren() {
    Document doc = parse(kSmall);
    DONE(tp::deleteKeepChildren(doc, "b", &err));
    QCOMPARE(doc.nodes[0].children(), (std::vector<std::string>{"a", "c", "d"}));
    QVERIFY(!doc.findNode("b"));
    std::string why;
    QVERIFY2(buildsCleanly(doc, &why), why.c_str());
    // A leaf: simply gone from its parent.
    DONE(tp::deleteKeepChildren(doc, "a", &err));
    QCOMPARE(doc.nodes[0].children(), (std::vector<std::string>{"c", "d"}));
    // In a scalar slot it needs exactly one child.
    Document l = parse(R"(nodes:
  top: {type: t/latch, child: mid}
  mid: {type: sequence, children: [k]}
  k: {type: condition, S: default}
)");
    DONE(tp::deleteKeepChildren(l, "mid", &err));
    QCOMPARE(text(l.nodes[0].body.find("child")->text()), QString("k"));
    Document l2 = parse(R"(nodes:
  top: {type: t/latch, child: mid}
  mid: {type: sequence, children: [k, j]}
  k: {type: condition, S: default}
  j: {type: condition, S: default}
)");
    REFUSED(l2, tp::deleteKeepChildren(l2, "mid", &err));
    REFUSED(l2, tp::deleteKeepChildren(l2, "nobody", &err));
}

void TestDocumentEdit::deleteKeepChildrenOfTheRoot() {
    Document doc = parse(kSmall);
    REFUSED(doc, tp::deleteKeepChildren(doc, "root", &err)); // two children would be two roots
    Document one = parse("root: r\nnodes:\n  r: {type: sequence, children: [s]}\n"
                         "  s: {type: selector, children: [a]}\n  a: {type: action}\n");
    DONE(tp::deleteKeepChildren(one, "r", &err));
    QCOMPARE(text(saveDocument(one)), QString(R"(root: s

nodes:
  s:
    type: selector
    children: [a]
  a:
    type: action
)"));
    Document c = parse("common: {root_child: r}\nnodes:\n  r: {type: sequence, children: [s]}\n"
                       "  s: {type: action}\n");
    DONE(tp::deleteKeepChildren(c, "r", &err));
    QCOMPARE(text(rootOf(c)), QString("s"));
    QCOMPARE(text(c.common.find("root_child")->text()), QString("s"));
}

void TestDocumentEdit::moveNode() {
    Document doc = parse(kSmall);
    DONE(tp::moveNode(doc, "a", "b", 1, &err));
    QCOMPARE(doc.nodes[0].children(), std::vector<std::string>{"b"});
    QCOMPARE(childrenOf(doc.nodes, "b"), (std::vector<std::string>{"c", "a", "d"}));
    // Same parent: the index is the final position.
    DONE(tp::moveNode(doc, "c", "b", -1, &err));
    QCOMPARE(childrenOf(doc.nodes, "b"), (std::vector<std::string>{"a", "d", "c"}));
    DONE(tp::moveNode(doc, "c", "b", 0, &err));
    QCOMPARE(childrenOf(doc.nodes, "b"), (std::vector<std::string>{"c", "a", "d"}));
    REFUSED(doc, tp::moveNode(doc, "b", "b", -1, &err));         // under itself
    REFUSED(doc, tp::moveNode(doc, "root", "d", -1, &err));      // under a descendant
    REFUSED(doc, tp::moveNode(doc, "b", "c", -1, &err));         // a leaf
    REFUSED(doc, tp::moveNode(doc, "c", "b", 3, &err));          // index
    REFUSED(doc, tp::moveNode(doc, "c", "root", 7, &err));       // index
    REFUSED(doc, tp::moveNode(doc, "nobody", "root", -1, &err)); // no node
    REFUSED(doc, tp::moveNode(doc, "c", "nobody", -1, &err));    // no parent
    // Detach: a top-level node.
    DONE(tp::moveNode(doc, "d", "", -1, &err));
    QCOMPARE(text(parentOf(doc.nodes, "d")), QString());
    QCOMPARE(childrenOf(doc.nodes, "b"), (std::vector<std::string>{"c", "a"}));
    // Out of a scalar argument: refused.
    Document l = parse(kLatch);
    REFUSED(l, tp::moveNode(l, "c", "top", -1, &err));
    DONE(tp::moveNode(l, "after", "top", 0, &err));
    QCOMPARE(childrenOf(l.nodes, "top"), (std::vector<std::string>{"after", "example"}));
}

void TestDocumentEdit::moveRootUnderUnattachedNode() {
    Document doc = parse("root: main\nnodes:\n  main: {type: sequence, children: [a]}\n  a: {type: action}\n"
                         "  holder: {type: parallel, children: []}\n");
    DONE(tp::moveNode(doc, "main", "holder", -1, &err));
    QCOMPARE(text(rootOf(doc)), QString("holder"));
    QCOMPARE(text(doc.root.text()), QString("holder"));
    std::string why;
    QVERIFY2(buildsCleanly(doc, &why), why.c_str());
}

void TestDocumentEdit::moveAmongSiblings() {
    Document doc = parse(kSmall);
    DONE(tp::moveAmongSiblings(doc.nodes, "a", 1, &err));
    QCOMPARE(doc.nodes[0].children(), (std::vector<std::string>{"b", "a"}));
    DONE(tp::moveAmongSiblings(doc.nodes, "a", -1, &err));
    QCOMPARE(doc.nodes[0].children(), (std::vector<std::string>{"a", "b"}));
    DONE(tp::moveAmongSiblings(doc.nodes, "a", 0, &err));
    REFUSED(doc, tp::moveAmongSiblings(doc.nodes, "a", -1, &err));   // already first
    REFUSED(doc, tp::moveAmongSiblings(doc.nodes, "b", 1, &err));    // already last
    REFUSED(doc, tp::moveAmongSiblings(doc.nodes, "root", 1, &err)); // no parent
    REFUSED(doc, tp::moveAmongSiblings(doc.nodes, "zz", 1, &err));
    Document l = parse(kLatch);
    REFUSED(l, tp::moveAmongSiblings(l.nodes, "c", 1, &err)); // a scalar argument
}

void TestDocumentEdit::changeTypeAndFields() {
    Document doc = parse(kSmall);
    DONE(changeType(doc.nodes, "b", "parallel", &err));
    DONE(changeType(doc.nodes, "root", "fallback", &err));
    QCOMPARE(text(doc.nodes[1 + 1].type()), QString("parallel"));
    QCOMPARE(text(doc.nodes[0].type()), QString("fallback"));
    QCOMPARE(doc.nodes[0].children(), (std::vector<std::string>{"a", "b"})); // children kept
    REFUSED(doc, changeType(doc.nodes, "a", "sequence", &err));              // a leaf
    REFUSED(doc, changeType(doc.nodes, "b", "action", &err));                // not a control type
    REFUSED(doc, changeType(doc.nodes, "b", "t/latch", &err));
    REFUSED(doc, changeType(doc.nodes, "zz", "sequence", &err));
    Document l = parse(kLatch);
    REFUSED(l, changeType(l.nodes, "example", "sequence", &err)); // templated

    DONE(setField(doc.nodes, "a", "S", Value::scalar("x = 2"), &err));
    DONE(setField(doc.nodes, "a", "F", Value::scalar("x > 5"), &err));
    DONE(removeField(doc.nodes, "a", "R", &err));
    QCOMPARE(text(nodesPart(doc)).section('\n', 4, 7),
             QString("  a:\n    type: condition\n    S: x = 2\n    F: x > 5"));
    Value assign = Value::map();
    assign.set("y", Value::scalar("y + 1"));
    assign.set("__STATE__d", Value::scalar("UNDEFINED"));
    DONE(setField(doc.nodes, "c", "assign", assign, &err));
    std::string why;
    QVERIFY2(buildsCleanly(doc, &why), why.c_str());
    REFUSED(doc, setField(doc.nodes, "a", "type", Value::scalar("action"), &err));
    REFUSED(doc, setField(doc.nodes, "b", "children", Value::list(), &err));
    REFUSED(doc, setField(doc.nodes, "a", "parent", Value::scalar("b"), &err));
    REFUSED(doc, setField(doc.nodes, "zz", "S", Value::scalar("1"), &err));
    REFUSED(doc, setField(doc.nodes, "a", "", Value::scalar("1"), &err));
    REFUSED(doc, removeField(doc.nodes, "a", "type", &err));
    REFUSED(doc, removeField(doc.nodes, "a", "nothing", &err));
    // Template arguments.
    Document t = parse(kLatch);
    t.nodes.push_back(newNode("spare", "condition"));
    DONE(setField(t.nodes, "example", "child", Value::scalar("spare"), &err)); // spare was top-level
    QCOMPARE(text(parentOf(t.nodes, "spare")), QString("example"));
    QCOMPARE(text(parentOf(t.nodes, "c")), QString());                               // c is now unattached
    REFUSED(t, setField(t.nodes, "example", "child", Value::scalar("after"), &err)); // after has a parent
    REFUSED(t, setField(t.nodes, "example", "child", Value::scalar("top"), &err));   // above it
    REFUSED(t, setField(t.nodes, "example", "child", Value::map(), &err));           // not a text
}

void TestDocumentEdit::renamePropagates() {
    const char* yaml = R"(common: {root_child: old, parameters: {online: 1}}
variables:
  input: [__STATE__old, x]
set: {__STATE__old: 3}
vars: {__STATE__old: 3, old: 7}
templates:
  latch:
    args: {required: [child]}
    nodes:
      $name: {type: skipper, children: [~mask, $child]}
      ~mask: {type: condition, S: __STATE__$child = SUCCESS, F: __STATE__$child = FAILURE, R: default}
    children: [$child]
nodes:
  old: {type: sequence, children: [w, kid]}
  w: {type: t/latch, child: kid2}
  kid2: {type: condition, S: "__STATE__old=SUCCESS|__STATE__old2 > 0", F: __STATE__old.x = 1, R: default}
  kid: {type: action, assign: {__STATE__old: UNDEFINED, y: "(__STATE__old)+old", old2: 1}}
  ab: {type: condition, parent: old, expr: __STATE__old != 3, true_state: S}
samples: [{__STATE__old: 1, x: 2}, {x: 1}]
)";
    Document doc = parse(yaml);
    Document before = doc;
    DONE(renameNode(doc, "old", "fresh", &err));
    QCOMPARE(text(saveDocument(doc)), QString(R"(common:
  root_child: fresh
  parameters:
    online: 1

variables:
  input: [__STATE__fresh, x]

set:
  __STATE__fresh: 3

vars:
  __STATE__fresh: 3
  old: 7

templates:
  latch:
    args:
      required: [child]
    nodes:
      $name:
        type: skipper
        children: [~mask, $child]
      ~mask:
        type: condition
        S: __STATE__$child = SUCCESS
        F: __STATE__$child = FAILURE
        R: default
    children: [$child]

nodes:
  fresh:
    type: sequence
    children: [w, kid]
  w:
    type: t/latch
    child: kid2
  kid2:
    type: condition
    S: __STATE__fresh=SUCCESS|__STATE__old2 > 0
    F: __STATE__old.x = 1
    R: default
  kid:
    type: action
    assign:
      __STATE__fresh: UNDEFINED
      y: (__STATE__fresh)+old
      old2: 1
  ab:
    type: condition
    parent: fresh
    expr: __STATE__fresh != 3
    true_state: S

samples:
  - __STATE__fresh: 1
    x: 2
  - x: 1
)"));
    // A templated node's argument, a child of a templated node, and `root:`.
    Document t = parse(std::string(kLatch) + "root: top\n");
    Document tBefore = t;
    DONE(renameNode(t, "c", "cond", &err));
    DONE(renameNode(t, "example", "ex", &err));
    DONE(renameNode(t, "top", "main", &err));
    QCOMPARE(text(t.root.text()), QString("main"));
    QCOMPARE(text(t.nodes[1].body.find("child")->text()), QString("cond"));
    QCOMPARE(text(t.nodes[3].body.find("assign")->find("done")->text()), QString("__STATE__ex"));
    QCOMPARE(text(t.nodes[3].body.find("assign")->find("masked")->text()), QString("__STATE___ex_mask"));
    SAME_RUN(tBefore, t, {{"c", "cond"}, {"example", "ex"}, {"top", "main"}, {"_example_mask", "_ex_mask"}});
    DONE(renameNode(t, "main", "main", &err)); // the same name: nothing to do
    // Runs the same, names aside.
    Document small = parse(kSmall);
    Document smallBefore = small;
    DONE(renameNode(small, "c", "setter", &err));
    QCOMPARE(text(small.nodes[4].body.find("S")->text()), QString("__STATE__setter = SUCCESS"));
    SAME_RUN(smallBefore, small, {{"c", "setter"}});
    Q_UNUSED(before);
}

void TestDocumentEdit::renameRefusals() {
    Document doc = parse(kLatch);
    REFUSED(doc, renameNode(doc, "c", "top", &err));           // another node
    REFUSED(doc, renameNode(doc, "c", "_example_mask", &err)); // made by the expansion
    REFUSED(doc, renameNode(doc, "c", "~mask", &err));         // not an identifier
    REFUSED(doc, renameNode(doc, "c", "2c", &err));
    REFUSED(doc, renameNode(doc, "c", "a b", &err));
    REFUSED(doc, renameNode(doc, "c", "", &err));
    REFUSED(doc, renameNode(doc, "nobody", "x", &err));
}

void TestDocumentEdit::renameInTemplate() {
    Document doc = parse(kLatch);
    Document before = doc;
    DONE(tp::renameInTemplate(doc, "latch", "~mask", "~guard", &err));
    QCOMPARE(text(doc.findNode("after")->body.find("assign")->find("masked")->text()),
             QString("__STATE___example_guard"));
    QCOMPARE(text(saveDocument(doc).substr(0, saveDocument(doc).find("nodes:\n  top"))), QString(R"(templates:
  latch:
    args:
      required: [child]
    nodes:
      $name:
        type: skipper
        children: [~guard, $child]
      ~guard:
        type: condition
        S: __STATE__$child = SUCCESS
        F: __STATE__$child = FAILURE
        R: default
    children: [$child]

)"));
    SAME_RUN(before, doc, {{"_example_mask", "_example_guard"}});
    // References by state and by argument inside the template; unpack sections follow too.
    Document r = load("../../shared/examples/abtm/test_template_parser.yaml");
    Document rBefore = r;
    TemplateDecl& latch = r.templates[0];
    DONE(tp::renameInTemplate(latch, "~seq", "~body", &err));
    NodeList nodes = templateNodes(latch);
    QCOMPARE(childrenOf(nodes, "~sel"), (std::vector<std::string>{"~body", "~remember_F"}));
    SAME_RUN(rBefore, r,
             {{"__seq_latches_latch1_seq", "__seq_latches_latch1_body"},
              {"__seq_latches_latch2_seq", "__seq_latches_latch2_body"}});
    TemplateDecl& seq = r.templates[1];
    DONE(tp::renameInTemplate(seq, "~latch1", "~first", &err));
    QCOMPARE(text(templateNodes(seq)[0].body.find("children")->items()[0].text()), QString("~first"));
    Document st = parse(R"(templates:
  watch:
    args: {required: [child]}
    nodes:
      $name: {type: sequence, children: [~probe, ~wrap]}
      ~probe: {type: condition, S: __STATE__~wrap = SUCCESS, R: default}
      ~wrap: {type: t/latch, child: $child}
    children: [$child]
    vars: {__STATE__~probe: 0}
nodes: {}
)");
    DONE(tp::renameInTemplate(st.templates[0], "~wrap", "~held", &err));
    DONE(tp::renameInTemplate(st.templates[0], "~probe", "~look", &err));
    NodeList w = templateNodes(st.templates[0]);
    QCOMPARE(text(w[1].body.find("S")->text()), QString("__STATE__~held = SUCCESS"));
    QCOMPARE(w[0].children(), (std::vector<std::string>{"~look", "~held"}));
    QCOMPARE(text(st.templates[0].body.find("vars")->entries()[0].key), QString("__STATE__~look"));
    // Refusals leave the template as it was.
    TemplateDecl& t = doc.templates[0];
    const Value keep = t.body;
    std::string err;
    QVERIFY(!tp::renameInTemplate(t, "$name", "~root", &err) && !err.empty());
    QVERIFY(!tp::renameInTemplate(t, "~guard", "$name", &err));
    QVERIFY(!tp::renameInTemplate(t, "~guard", "$other", &err));
    QVERIFY(!tp::renameInTemplate(t, "~guard", "~", &err));
    QVERIFY(!tp::renameInTemplate(t, "~guard", "$name", &err));
    QVERIFY(!tp::renameInTemplate(t, "~nothing", "~x", &err));
    QVERIFY(t.body == keep);
}

void TestDocumentEdit::renameTemplate() {
    Document doc = load("../../shared/examples/abtm/test_template_parser.yaml");
    Document before = doc;
    DONE(tp::renameTemplate(doc, "latch", "memory_latch", &err));
    const std::string s = saveDocument(doc);
    QVERIFY(s.find("  memory_latch:\n    args:") != std::string::npos);
    QVERIFY(s.find("type: t/memory_latch\n        child: $child1") != std::string::npos); // in seq_w_latches
    QVERIFY(s.find("t/latch") == std::string::npos);
    SAME_RUN(before, doc);
    DONE(tp::renameTemplate(doc, "seq_w_latches", "pair", &err));
    QVERIFY(saveDocument(doc).find("    type: t/pair\n") != std::string::npos); // the document's node
    SAME_RUN(before, doc);
    REFUSED(doc, tp::renameTemplate(doc, "pair", "memory_latch", &err)); // taken
    REFUSED(doc, tp::renameTemplate(doc, "pair", "latch_reset", &err));  // a built-in's name
    REFUSED(doc, tp::renameTemplate(doc, "pair", "a b", &err));
    REFUSED(doc, tp::renameTemplate(doc, "nothing", "x", &err));
    Document builtin = parse(kLatch);
    builtin.templates.clear();
    REFUSED(builtin, tp::renameTemplate(builtin, "latch", "mine", &err)); // built in
    // template/NAME spelling.
    Document spelled =
        parse(std::string(kLatch).replace(std::string(kLatch).find("t/latch"), 7, "template/latch"));
    DONE(tp::renameTemplate(spelled, "latch", "hold", &err));
    QCOMPARE(text(spelled.nodes[1].type()), QString("template/hold"));
}

void TestDocumentEdit::subtreeToYaml() {
    Document doc = parse(kSmall);
    QCOMPARE(text(tp::subtreeToYaml(doc.nodes, "b")), QString(R"(b:
  type: selector
  children: [c, d]

c:
  type: action
  assign:
    y: 1

d:
  type: condition
  S: __STATE__c = SUCCESS
  F: default
)"));
    QCOMPARE(text(tp::subtreeToYaml(doc.nodes, "nobody")), QString());
    // It pastes under `nodes:` as text, indented: the file reads back with the same nodes.
    std::string clip = tp::subtreeToYaml(doc.nodes, "b");
    std::string indented;
    for (std::size_t pos = 0; pos < clip.size();) {
        std::size_t end = clip.find('\n', pos);
        std::string line = clip.substr(pos, end - pos);
        indented += (line.empty() ? "" : "  ") + line + "\n";
        pos = end + 1;
    }
    Document back = parse("nodes:\n" + indented);
    QCOMPARE(back.nodes.size(), std::size_t(3));
    QVERIFY(back.nodes[0] == doc.nodes[2]);
    QVERIFY(back.nodes[2] == doc.nodes[4]);
}

void TestDocumentEdit::pasteWithClashes() {
    Document doc = parse(kSmall);
    const std::string clip = tp::subtreeToYaml(doc.nodes, "b");
    std::string root;
    DONE(pasteSubtree(doc.nodes, doc, clip, "root", 1, &root, &err));
    QCOMPARE(text(root), QString("b_2"));
    QCOMPARE(doc.nodes[0].children(), (std::vector<std::string>{"a", "b_2", "b"}));
    QCOMPARE(text(nodesPart(doc)), QString(R"(nodes:
  root:
    type: sequence
    children: [a, b_2, b]
  a:
    type: condition
    S: x = 1
    R: default
  b:
    type: selector
    children: [c, d]
  c:
    type: action
    assign:
      y: 1
  d:
    type: condition
    S: __STATE__c = SUCCESS
    F: default
  b_2:
    type: selector
    children: [c_2, d_2]
  c_2:
    type: action
    assign:
      y: 1
  d_2:
    type: condition
    S: __STATE__c_2 = SUCCESS
    F: default

samples:
  - x: 0
  - x: 1
  - x: 0
)"));
    // Again: the next free names; pasted top-level (unattached).
    DONE(pasteSubtree(doc.nodes, doc, clip, "", -1, &root, &err));
    QCOMPARE(text(root), QString("b_3"));
    QCOMPARE(text(parentOf(doc.nodes, "b_3")), QString());
    QCOMPARE(childrenOf(doc.nodes, "b_3"), (std::vector<std::string>{"c_3", "d_3"}));
    // A pasted name that clashes with a name the document's expansion makes, and a templated node's
    // argument among the pasted nodes.
    Document l = parse(kLatch);
    const std::string lclip =
        "example: {type: t/latch, child: c}\nc: {type: condition, S: __STATE__example = 1}\n"
        "_example_mask: {type: action}\n";
    DONE(pasteSubtree(l.nodes, l, lclip, "top", -1, &root, &err));
    QCOMPARE(text(root), QString("example_2"));
    const NodeDecl* e2 = l.findNode("example_2");
    QVERIFY(e2);
    QCOMPARE(text(e2->body.find("child")->text()), QString("c_2"));
    QCOMPARE(text(l.findNode("c_2")->body.find("S")->text()), QString("__STATE__example_2 = 1"));
    QVERIFY(l.findNode("_example_mask_2"));
    QCOMPARE(childrenOf(l.nodes, "top"),
             (std::vector<std::string>{"example", "after", "example_2", "_example_mask_2"}));
    std::string why;
    QVERIFY2(buildsCleanly(l, &why), why.c_str());
    // A whole document pasted: its `nodes:`.
    Document w = parse(kSmall);
    DONE(pasteSubtree(w.nodes, w, "nodes:\n  q: {type: action}\nvars: {z: 1}\n", "b", 0, &root, &err));
    QCOMPARE(childrenOf(w.nodes, "b"), (std::vector<std::string>{"q", "c", "d"}));
    // A pasted node already named `name_2` and one that will be renamed to it: no collision.
    Document n = parse("nodes:\n  r: {type: sequence, children: [a]}\n  a: {type: action}\n");
    DONE(pasteSubtree(n.nodes, n, "a: {type: sequence, children: [a_2]}\na_2: {type: action}\n", "r", -1,
                      &root, &err));
    QCOMPARE(text(root), QString("a_3"));
    QCOMPARE(childrenOf(n.nodes, "a_3"), std::vector<std::string>{"a_2"});
}

void TestDocumentEdit::pasteRefusals() {
    Document doc = parse(kSmall);
    REFUSED(doc, pasteSubtree(doc.nodes, doc, "a: [unclosed", "root", -1, nullptr, &err));
    QString message;
    {
        std::string err;
        pasteSubtree(doc.nodes, doc, "a: {type: action}\na: {type: action}\n", "root", -1, nullptr, &err);
        message = text(err);
    }
    QVERIFY2(message.contains("line 2"), qPrintable(message)); // the parser's place and message
    REFUSED(doc, pasteSubtree(doc.nodes, doc, "", "root", -1, nullptr, &err));
    REFUSED(doc, pasteSubtree(doc.nodes, doc, "- a\n- b\n", "root", -1, nullptr, &err));
    REFUSED(doc, pasteSubtree(doc.nodes, doc, "q: {S: 1}\n", "root", -1, nullptr, &err)); // no type
    REFUSED(doc, pasteSubtree(doc.nodes, doc, "q: 3\n", "root", -1, nullptr, &err));      // not a map
    REFUSED(doc, pasteSubtree(doc.nodes, doc, "q: {type: sequence, children: [zz]}\n", "root", -1, nullptr,
                              &err)); // a child that is not pasted
    REFUSED(doc, pasteSubtree(doc.nodes, doc, "q: {type: action}\n", "nobody", -1, nullptr, &err));
    REFUSED(doc, pasteSubtree(doc.nodes, doc, "q: {type: action}\n", "a", -1, nullptr, &err));   // a leaf
    REFUSED(doc, pasteSubtree(doc.nodes, doc, "q: {type: action}\n", "root", 9, nullptr, &err)); // index
    REFUSED(doc, pasteSubtree(doc.nodes, doc,
                              "p: {type: sequence, children: [q]}\nq: {type: sequence, children: [p]}\n",
                              "root", -1, nullptr, &err)); // only a cycle
}

void TestDocumentEdit::pasteIntoTemplateCollection() {
    Document doc = parse(kLatch);
    TemplateDecl& t = doc.templates[0];
    NodeList nodes = templateNodes(t);
    // Copy the mask inside the template: `~mask_2`.
    std::string clip = tp::subtreeToYaml(nodes, "~mask");
    std::string root;
    DONE(pasteSubtree(nodes, doc, clip, "$name", 1, &root, &err));
    QCOMPARE(text(root), QString("~mask_2"));
    // A document subtree pasted into a template keeps plain names; a `$x` becomes `~x`.
    DONE(pasteSubtree(nodes, doc, "$name: {type: sequence, children: [~k]}\n~k: {type: action}\n", "$name",
                      -1, &root, &err));
    QCOMPARE(text(root), QString("~name"));
    QCOMPARE(childrenOf(nodes, "~name"), std::vector<std::string>{"~k"});
    // A template's `$child` items may be pasted into a template (not into a document).
    NodeList other = nodes;
    DONE(pasteSubtree(other, doc, tp::subtreeToYaml(nodes, "$name"), "", -1, &root, &err));
    QCOMPARE(text(root), QString("~name_2"));
    QCOMPARE(findChildrenRaw(other, "~name_2"),
             (std::vector<std::string>{"~mask_3", "~mask_4", "$child", "~name_3"}));
    Document plain = parse(kSmall);
    REFUSED(plain,
            pasteSubtree(plain.nodes, plain, tp::subtreeToYaml(nodes, "$name"), "b", -1, nullptr, &err));
    setTemplateNodes(t, nodes);
    QCOMPARE(text(saveDocument(doc).substr(0, saveDocument(doc).find("\nnodes:"))), QString(R"(templates:
  latch:
    args:
      required: [child]
    nodes:
      $name:
        type: skipper
        children: [~mask, ~mask_2, $child, ~name]
      ~mask:
        type: condition
        S: __STATE__$child = SUCCESS
        F: __STATE__$child = FAILURE
        R: default
      ~mask_2:
        type: condition
        S: __STATE__$child = SUCCESS
        F: __STATE__$child = FAILURE
        R: default
      ~name:
        type: sequence
        children: [~k]
      ~k:
        type: action
    children: [$child]
)"));
    std::string why;
    QVERIFY2(buildsCleanly(doc, &why), why.c_str());
    // A template's nodes pasted into the document lose their `~`.
    Document d = parse(kSmall);
    DONE(pasteSubtree(d.nodes, d,
                      "~m: {type: sequence, children: [~n]}\n~n: {type: condition, S: __STATE__~m = 1}\n",
                      "b", -1, &root, &err));
    QCOMPARE(text(root), QString("m"));
    QCOMPARE(text(d.findNode("n")->body.find("S")->text()), QString("__STATE__m = 1"));
}

void TestDocumentEdit::operationsOnTemplateCollections() {
    Document doc = load("../../shared/examples/abtm/test_template_parser.yaml");
    Document before = doc;
    TemplateDecl& latch = doc.templates[0];
    NodeList nodes = templateNodes(latch);
    QCOMPARE(subtree(nodes, "$name"),
             (std::vector<std::string>{"$name", "~cond", "~sel", "~seq", "~remember_S", "~remember_F"}));
    std::string err;
    // `$name` is the template's root.
    QVERIFY(!tp::deleteSubtree(nodes, "$name", &err));
    QVERIFY(!tp::deleteKeepChildren(nodes, "$name", &err));
    QVERIFY(!tp::moveNode(nodes, "$name", "~sel", -1, &err));
    QVERIFY(!tp::insertParent(nodes, "$name", newNode("~p", "sequence"), &err));
    // Wrap ~seq in a parallel (same result: one child) and move ~remember_F first: runs the same shape.
    DONE(tp::insertParent(nodes, "~seq", newNode("~par", "parallel"), &err));
    QCOMPARE(childrenOf(nodes, "~sel"), (std::vector<std::string>{"~par", "~remember_F"}));
    DONE(tp::deleteKeepChildren(nodes, "~par", &err));
    QCOMPARE(childrenOf(nodes, "~sel"), (std::vector<std::string>{"~seq", "~remember_F"}));
    DONE(tp::addNode(nodes, newNode("~noop", "action"), "~seq", -1, &err));
    QCOMPARE(childrenOf(nodes, "~seq"),
             (std::vector<std::string>{"~remember_S", "~noop"})); // $child is no node
    QCOMPARE(nodes[3].children(), (std::vector<std::string>{"$child", "~remember_S", "~noop"}));
    DONE(tp::deleteSubtree(nodes, "~noop", &err));
    DONE(tp::moveAmongSiblings(nodes, "~remember_F", -1, &err));
    DONE(tp::moveAmongSiblings(nodes, "~remember_F", 1, &err));
    setTemplateNodes(latch, nodes);
    QCOMPARE(text(saveDocument(doc)), text(saveDocument(before)));
}

void TestDocumentEdit::abtm2ParentFields() {
    const char* yaml = R"(vars: {count: 2}
nodes:
  side: {type: action, parent: top, expr: "count = count + 1"}
  top: {type: sequence, parent: "", children: [check, side]}
  check: {type: condition, parent: top, expr: count < 10, true_state: S, false_state: F}
)";
    Document doc = parse(yaml);
    DONE(addNode(doc.nodes, newNode("extra", "action"), "top", -1, &err));
    QCOMPARE(text(doc.findNode("extra")->body.find("parent")->text()), QString("top"));
    DONE(insertParent(doc, "top", newNode("main", "parallel"), &err));
    QCOMPARE(text(rootOf(doc)), QString("main"));
    QCOMPARE(text(doc.findNode("top")->body.find("parent")->text()), QString("main"));
    QVERIFY(doc.findNode("main")->body.find("parent")->quoted);
    std::string why;
    QVERIFY2(buildsCleanly(doc, &why), why.c_str());
    DONE(tp::moveNode(doc, "side", "main", 0, &err));
    QCOMPARE(text(doc.findNode("side")->body.find("parent")->text()), QString("main"));
    DONE(renameNode(doc, "top", "body", &err));
    QCOMPARE(text(doc.findNode("check")->body.find("parent")->text()), QString("body"));
    // Deleting the root with one child: the child becomes the marked root.
    DONE(tp::deleteSubtree(doc, "side", &err));
    DONE(tp::deleteKeepChildren(doc, "main", &err));
    QCOMPARE(text(rootOf(doc)), QString("body"));
    QVERIFY(doc.findNode("body")->body.find("parent")->quoted);
    QVERIFY2(buildsCleanly(doc, &why), why.c_str());
    // Pasted roots: `parent:` names their new parent (a pasted `parent: ""` is not a second root).
    std::string root;
    DONE(pasteSubtree(doc.nodes, doc, tp::subtreeToYaml(doc.nodes, "body"), "body", -1, &root, &err));
    QCOMPARE(text(root), QString("body_2"));
    QCOMPARE(text(doc.findNode("body_2")->body.find("parent")->text()), QString("body"));
    QCOMPARE(text(doc.findNode("check_2")->body.find("parent")->text()), QString("body_2"));
    QCOMPARE(text(rootOf(doc)), QString("body"));
    QVERIFY2(buildsCleanly(doc, &why), why.c_str());
}

void TestDocumentEdit::makeTemplateSmall() {
    Document doc = parse(R"(nodes:
  top: {type: sequence, children: [guard, tail]}
  guard: {type: selector, color: red, children: [check, c]}
  check: {type: condition, S: __STATE__c = SUCCESS, F: limit > 3, R: default}
  c: {type: sequence, children: [c1]}
  c1: {type: action, assign: {n: n + 1}}
  tail: {type: condition, S: __STATE__check = SUCCESS, F: default}
samples: [{limit: 0}, {limit: 5}, {limit: 1}, {__STATE__check: 3}]
)");
    Document before = doc;
    MakeTemplateSpec spec;
    spec.templateName = "guarded";
    spec.root = "guard";
    spec.nodeArgs = {{"c", "child"}};
    spec.valueArgs = {{"check", "F", "fail_if"}};
    DONE(makeTemplate(doc, spec, &err));
    QCOMPARE(text(saveDocument(doc)), QString(R"(templates:
  guarded:
    args:
      required: [child, fail_if]
    nodes:
      $name:
        type: selector
        children: [~check, $child]
      ~check:
        type: condition
        S: __STATE__$child = SUCCESS
        F: $fail_if
        R: default
    children: [$child]

nodes:
  top:
    type: sequence
    children: [guard, tail]
  guard:
    type: t/guarded
    color: red
    child: c
    fail_if: limit > 3
  c:
    type: sequence
    children: [c1]
  c1:
    type: action
    assign:
      n: n + 1
  tail:
    type: condition
    S: __STATE___guard_check = SUCCESS
    F: default

samples:
  - limit: 0
  - limit: 5
  - limit: 1
  - __STATE___guard_check: 3
)"));
    SAME_RUN(before, doc, {{"check", "_guard_check"}}, 6);
    // It reads back and runs from the saved text, and the instance shows `c` as its child.
    QCOMPARE(text(parentOf(doc.nodes, "c")), QString("guard"));
    // Inlining it again gives the expansion's names, and the same run.
    Document back = doc;
    DONE(inlineInstance(back, "guard", &err));
    QVERIFY(back.findNode("_guard_check"));
    SAME_RUN(before, back, {{"check", "_guard_check"}}, 6);
}

void TestDocumentEdit::makeTemplateRunsTheSame() {
    // A subtree without node arguments, with a templated node inside and an ABTM-2 root marker.
    Document doc = parse(R"(vars: {x: 0}
nodes:
  root: {type: parallel, parent: "", children: [tick, body]}
  tick: {type: action, assign: {x: x + 1, m: __STATE___l_mask}}
  body: {type: sequence, children: [l, act]}
  l: {type: t/latch, child: wait}
  wait: {type: condition, S: x > 3, R: default}
  act: {type: action, assign: {seen: __STATE__wait + __STATE__l}}
)");
    Document before = doc;
    MakeTemplateSpec spec;
    spec.templateName = "all";
    spec.root = "root";
    DONE(makeTemplate(doc, spec, &err));
    QCOMPARE(doc.nodes.size(), std::size_t(1));
    // Inside the template, the latch's mask is written with `~` for the instance's prefix.
    QCOMPARE(text(templateNodes(doc.templates[0])[1].body.find("assign")->find("m")->text()),
             QString("__STATE___~l_mask"));
    QCOMPARE(text(nodesPart(doc)), QString("nodes:\n  root:\n    type: t/all\n    parent: \"\"\n"));
    SAME_RUN(before, doc,
             {{"tick", "_root_tick"},
              {"body", "_root_body"},
              {"l", "_root_l"},
              {"wait", "_root_wait"},
              {"act", "_root_act"},
              {"_l_mask", "__root_l_mask"}},
             8);
    // With the latch's child as a node argument: it stays in the document.
    Document d2 = before;
    spec.templateName = "body_t";
    spec.root = "body";
    spec.nodeArgs = {{"wait", "cond"}};
    spec.valueArgs = {{"act", "assign", "what"}}; // a map: not an argument
    REFUSED(d2, makeTemplate(d2, spec, &err));
    spec.valueArgs = {};
    DONE(makeTemplate(d2, spec, &err));
    QVERIFY(d2.findNode("wait"));
    QCOMPARE(text(d2.findNode("body")->body.find("cond")->text()), QString("wait"));
    const TemplateDecl* t = d2.findTemplate("body_t");
    QVERIFY(t);
    NodeList tn = templateNodes(*t);
    QCOMPARE(text(tn[1].name), QString("~l"));
    QCOMPARE(text(tn[1].body.find("child")->text()), QString("$cond"));
    QCOMPARE(text(tn[2].body.find("assign")->find("seen")->text()), QString("__STATE__$cond + __STATE__~l"));
    // The outside reference to the mask the latch makes follows it one level down.
    QCOMPARE(text(d2.findNode("tick")->body.find("assign")->find("m")->text()),
             QString("__STATE____body_l_mask"));
    SAME_RUN(before, d2, {{"l", "_body_l"}, {"act", "_body_act"}, {"_l_mask", "__body_l_mask"}}, 8);
}

void TestDocumentEdit::makeTemplateFlightExample() {
    Document doc = load("../../shared/examples/abtm/flight_test.yaml");
    Diagnostics d;
    doc.samples = parse(R"(samples:
  - {start_tree: 777}
  - {SIG_go: 1}
  - {cmd_flight_start_response: 0}
  - {cmd_flight_start_response: 1}
  - {SIG_skip: 1}
  - {error_code: 5}
  - {start_tree: -1}
)")
                      .samples;
    Document before = doc;
    std::string why;
    QVERIFY2(buildsCleanly(doc, &why), why.c_str());
    // tree_body: the entering part moves into the template, the execution stays as a node argument.
    MakeTemplateSpec spec;
    spec.templateName = "enter_then";
    spec.root = "tree_body";
    spec.nodeArgs = {{"tree_exec", "exec"}};
    spec.valueArgs = {{"on_go_if", "S", "go_when"}};
    DONE(makeTemplate(doc, spec, &err));
    QVERIFY2(buildsCleanly(doc, &why), why.c_str());
    std::map<std::string, std::string> rename;
    for (const char* m :
         {"on_enter_tree", "on_skip", "on_skip_if", "on_skip_act", "on_go", "on_go_if", "on_go_act"})
        rename[m] = "_tree_body_" + std::string(m);
    SAME_RUN(before, doc, rename, 7);
    QCOMPARE(text(doc.findNode("tree_body")->body.find("go_when")->text()), QString("SIG_go = 1"));
    QVERIFY(doc.findNode("tree_exec") && doc.findNode("send_start"));
    // It still loads from the saved text as a whole and the common.root_child is untouched.
    QCOMPARE(text(rootOf(doc)), QString("main"));
    // And a second template made from the first one's node argument subtree.
    MakeTemplateSpec second;
    second.templateName = "start";
    second.root = "send_start";
    DONE(makeTemplate(doc, second, &err));
    rename["if_send_start_done"] = "_send_start_if_send_start_done";
    rename["send_start_action"] = "_send_start_send_start_action";
    SAME_RUN(before, doc, rename, 7);
}

void TestDocumentEdit::makeTemplateRefusals() {
    Document doc = parse(kLatch);
    doc.nodes.push_back(newNode("_top_after", "action")); // what `after` would become
    auto spec = [](std::string name, std::string root) {
        MakeTemplateSpec s;
        s.templateName = std::move(name);
        s.root = std::move(root);
        return s;
    };
    REFUSED(doc, makeTemplate(doc, spec("latch", "top"), &err));       // a template of the document
    REFUSED(doc, makeTemplate(doc, spec("latch_reset", "top"), &err)); // a built-in
    REFUSED(doc, makeTemplate(doc, spec("a b", "top"), &err));
    REFUSED(doc, makeTemplate(doc, spec("t", "nobody"), &err));
    REFUSED(doc, makeTemplate(doc, spec("t", "example"), &err)); // a templated root
    REFUSED(doc, makeTemplate(doc, spec("t", "top"), &err));     // `_top_after` exists
    MakeTemplateSpec s = spec("t", "top");
    s.nodeArgs = {{"after", "type"}};
    REFUSED(doc, makeTemplate(doc, s, &err)); // reserved
    s.nodeArgs = {{"after", "a-b"}};
    REFUSED(doc, makeTemplate(doc, s, &err));
    s.nodeArgs = {{"nobody", "x"}};
    REFUSED(doc, makeTemplate(doc, s, &err));
    s.nodeArgs = {{"top", "x"}};
    REFUSED(doc, makeTemplate(doc, s, &err)); // the root
    s.nodeArgs = {{"example", "x"}, {"c", "y"}};
    REFUSED(doc, makeTemplate(doc, s, &err)); // c is inside example
    s.nodeArgs = {{"after", "x"}, {"example", "x"}};
    REFUSED(doc, makeTemplate(doc, s, &err)); // the same argument twice
    s.nodeArgs = {{"after", "x"}};
    s.valueArgs = {{"after", "assign", "y"}};
    REFUSED(doc, makeTemplate(doc, s, &err)); // `after` stays in the document: not a value argument
    Document small = parse(kSmall);
    MakeTemplateSpec v = spec("t", "b");
    v.valueArgs = {{"d", "children", "k"}};
    REFUSED(small, makeTemplate(small, v, &err));
    v.valueArgs = {{"d", "nothing", "k"}};
    REFUSED(small, makeTemplate(small, v, &err));
    v.valueArgs = {{"a", "S", "k"}}; // not in the subtree
    REFUSED(small, makeTemplate(small, v, &err));
    v.valueArgs = {{"d", "S", "k"}, {"d", "S", "k2"}};
    REFUSED(small, makeTemplate(small, v, &err));
    Document dollar =
        parse("nodes:\n  r: {type: sequence, children: [a]}\n  a: {type: action, assign: {x: 1}, "
              "note: costs $5}\n");
    REFUSED(dollar, makeTemplate(dollar, spec("t", "r"), &err)); // `$5` would be substituted
}

void TestDocumentEdit::inlineLatch() {
    Document doc = load("examples/latch.yaml");
    Document before = doc;
    DONE(inlineInstance(doc, "example", &err));
    QCOMPARE(text(nodesPart(doc)), QString(R"(nodes:
  example:
    type: skipper
    children: [_example_mask, c]
  _example_mask:
    type: condition
    S: __STATE__c = SUCCESS
    F: __STATE__c = FAILURE
    R: default
  c:
    type: condition
    S: x = 1
    F: x = 2
    R: default

samples:
  - x: 0
  - x: 0
  - x: 1
  - x: 2
  - x: 0
)"));
    SAME_RUN(before, doc, {}, 5);
    QCOMPARE(text(stateHistory(*buildFromText(saveDocument(doc), "t.yaml"), "example", 5)), QString("RRSSS"));
    // View fields of the instance go to its `$name` node, as in the expansion.
    Document v =
        parse(std::string(kLatch).replace(std::string(kLatch).find("child: c}"), 9, "child: c, hide: 1}"));
    DONE(inlineInstance(v, "example", &err));
    QCOMPARE(text(v.findNode("example")->body.find("hide")->text()), QString("1"));
}

void TestDocumentEdit::inlineSequenceStar() {
    Document doc = load("examples/sequence_star.yaml");
    Document before = doc;
    DONE(inlineInstance(doc, "mission", &err));
    // construct + unpack: one latch per child, still templated one level down.
    const std::string part = nodesPart(doc);
    QCOMPARE(text(part.substr(0, part.find("  take_off:"))), QString(R"(nodes:
  mission:
    type: sequence
    children: [_mission_latch_0, _mission_latch_1, _mission_latch_2]
  _mission_latch_0:
    type: t/latch
    child: take_off
  _mission_latch_1:
    type: t/latch
    child: fly_to_goal
  _mission_latch_2:
    type: t/latch
    child: land
)"));
    SAME_RUN(before, doc, {}, 5);
    // And once more, one of the latches.
    DONE(inlineInstance(doc, "_mission_latch_1", &err));
    QVERIFY(doc.findNode("__mission_latch_1_mask"));
    SAME_RUN(before, doc, {}, 5);
}

void TestDocumentEdit::inlineNestedAndVars() {
    Document doc = load("../../shared/examples/abtm/test_template_parser.yaml");
    doc.samples = parse("samples: [{start_tree: 777, SIG_go: 1}, {SIG_go: 1}, {start_tree: 777}]\n").samples;
    Document before = doc;
    DONE(inlineInstance(doc, "seq_latches", &err));
    const NodeDecl* l1 = doc.findNode("_seq_latches_latch1");
    QVERIFY(l1 && l1->isTemplated());
    QCOMPARE(text(l1->body.find("child")->text()), QString("on_go_act1"));
    SAME_RUN(before, doc, {}, 6);
    DONE(inlineInstance(doc, "_seq_latches_latch1", &err)); // optional default `mem: ~mem` resolved
    QCOMPARE(text(doc.findNode("__seq_latches_latch1_cond")->body.find("S")->text()),
             QString("__seq_latches_latch1_sub = 1 & __seq_latches_latch1_mem = 1"));
    SAME_RUN(before, doc, {}, 6);
    // Template `vars` join the document's `vars`; unpacked ones too.
    Document v = parse(R"(vars: {u: 0, shared: 4}
templates:
  fanout:
    args:
      required: [targets]
      construct:
        setters: {from: targets, V: "~set_$K"}
    vars: {~count: 2, shared: 4}
    nodes:
      $name: {type: sequence, children: $setters}
    unpack:
      targets:
        nodes:
          ~set_$K: {type: action, assign: {$V: $K + 10 + ~count}}
        vars:
          ~seen_$K: 5
    children: []
nodes:
  f: {type: t/fanout, targets: [u, w]}
)");
    Document vBefore = v;
    DONE(inlineInstance(v, "f", &err));
    QCOMPARE(text(saveDocument(v)).left(text(saveDocument(v)).indexOf("templates:")), QString(R"(vars:
  u: 0
  shared: 4
  _f_count: 2
  _f_seen_0: 5
  _f_seen_1: 5

)"));
    SAME_RUN(vBefore, v, {}, 2);
}

void TestDocumentEdit::inlineRefusals() {
    Document doc = parse(kLatch);
    REFUSED(doc, inlineInstance(doc, "c", &err));      // not templated
    REFUSED(doc, inlineInstance(doc, "nobody", &err)); // no node
    Document u = parse("nodes:\n  a: {type: t/nothing_like_it}\n");
    REFUSED(u, inlineInstance(u, "a", &err));
    Document missing = parse("nodes:\n  a: {type: t/latch}\n"); // no `child`
    REFUSED(missing, inlineInstance(missing, "a", &err));
    QString message;
    {
        std::string err;
        inlineInstance(missing, "a", &err);
        message = text(err);
    }
    QVERIFY2(message.contains("misses the required argument `child`"), qPrintable(message));
    Document clash = parse(kLatch);
    clash.nodes.push_back(newNode("_example_mask", "action"));
    REFUSED(clash, inlineInstance(clash, "example", &err));
}

void TestDocumentEdit::examplesStillLoadAfterEdits_data() {
    QTest::addColumn<QString>("file");
    for (const char* f :
         {"examples/latch.yaml", "examples/sequence_star.yaml", "../../shared/examples/abtm/flight_test.yaml",
          "../../shared/examples/abtm/test_template_parser.yaml"})
        QTest::newRow(f) << QString(f);
}

void TestDocumentEdit::examplesStillLoadAfterEdits() {
    QFETCH(QString, file);
    Document doc = load(file.toStdString());
    Document original = doc;
    const std::string root = rootOf(doc);
    QVERIFY(!root.empty());
    std::string why;
    // Copy the whole tree and paste it under a new parallel above the root; rename the root; inline every
    // templated node of the document, one level; the result still builds cleanly every step of the way.
    const std::string clip = tp::subtreeToYaml(doc.nodes, root);
    DONE(insertParent(doc, root, newNode(uniqueName(doc, "both"), "parallel"), &err));
    QVERIFY2(buildsCleanly(doc, &why), why.c_str());
    std::string pasted;
    DONE(pasteSubtree(doc.nodes, doc, clip, rootOf(doc), -1, &pasted, &err));
    QVERIFY2(buildsCleanly(doc, &why), (why + saveDocument(doc)).c_str());
    DONE(renameNode(doc, root, uniqueName(doc, root + "_renamed"), &err));
    QVERIFY2(buildsCleanly(doc, &why), why.c_str());
    // The original tree, renamed and inlined, runs exactly as before.
    Document inl = original;
    for (bool again = true; again;) {
        again = false;
        for (const auto& n : inl.nodes)
            if (n.isTemplated()) {
                const std::string name = n.name;
                DONE(inlineInstance(inl, name, &err));
                again = true;
                break;
            }
    }
    QVERIFY(
        std::none_of(inl.nodes.begin(), inl.nodes.end(), [](const NodeDecl& n) { return n.isTemplated(); }));
    SAME_RUN(original, inl, {}, 20);
    QVERIFY2(buildsCleanly(inl, &why), why.c_str());
    const std::string saved = saveDocument(inl);
    Diagnostics d;
    std::optional<Document> reread = parseDocument(saved, original.path, d);
    QVERIFY(reread && *reread == inl);
}

QTEST_GUILESS_MAIN(TestDocumentEdit)
#include "test_document_edit.moc"

void TestDocumentEdit::renameInTemplateRefusesWhatBreaksTheTree() {
    Document doc = parse(kLatch);
    // The instance would make `c`, which the file has, or `top`, its own ancestor.
    REFUSED(doc, tp::renameInTemplate(doc, "latch", "~mask", "c", &err));
    REFUSED(doc, tp::renameInTemplate(doc, "latch", "~mask", "top", &err));
    const Document before = doc;
    DONE(tp::renameInTemplate(doc, "latch", "~mask", "~gate", &err));
    SAME_RUN(before, doc, {{"_example_mask", "_example_gate"}});
}

void TestDocumentEdit::conditionStyleSwitchDecidesTheSame_data() {
    QTest::addColumn<QString>("condition");
    QTest::addColumn<QString>("switched"); // the fields after the switch, in order
    QTest::newRow("S and a default") << "type: condition, S: x > 1, R: default"
                                     << "type: condition, expr: x > 1, true_state: S, false_state: R";
    QTest::newRow("F without default") << "type: condition, F: x = 2"
                                       << "type: condition, expr: x = 2, true_state: F, false_state: R";
    QTest::newRow("only a default") << "type: condition, S: default"
                                    << "type: condition, expr: 1, true_state: S, false_state: S";
    QTest::newRow("abtm-2, both states") << "type: condition, expr: x > 1, true_state: F, false_state: S"
                                         << "type: condition, F: x > 1, S: default";
    QTest::newRow("abtm-2, states absent") << "type: condition, expr: x < 2"
                                           << "type: condition, S: x < 2, R: default";
    QTest::newRow("abtm-2, one state") << "type: condition, expr: x, true_state: R, false_state: R"
                                       << "type: condition, R: default";
}

void TestDocumentEdit::conditionStyleSwitchDecidesTheSame() {
    QFETCH(QString, condition);
    QFETCH(QString, switched);
    const std::string yaml = "nodes:\n  root: {type: sequence, children: [c, go]}\n  c: {" +
                             condition.toStdString() +
                             "}\n  go: {type: action, assign: {n: n + 1}}\n"
                             "samples: [{x: 0}, {x: 1}, {x: 2}, {x: 3}, {x: 1}]\n";
    Document before = parse(yaml);
    Document doc = before;
    DONE(switchConditionStyle(doc.nodes, "c", &err));
    QStringList fields;
    for (const auto& e : doc.findNode("c")->body.entries()) fields << text(e.key + ": " + e.value.text());
    QCOMPARE(fields.join(", "), switched);
    SAME_RUN(before, doc, {}, 5);
    // And back: the same decisions again.
    Document back = doc;
    DONE(switchConditionStyle(back.nodes, "c", &err));
    SAME_RUN(before, back, {}, 5);
    // Two expressions have no expr form; UNDEFINED has no S/F/R form.
    Document two = parse("nodes:\n  c: {type: condition, S: x > 1, F: x < 0, R: default}\n");
    REFUSED(two, switchConditionStyle(two.nodes, "c", &err));
    Document undef = parse("nodes:\n  c: {type: condition, expr: x, true_state: U}\n");
    REFUSED(undef, switchConditionStyle(undef.nodes, "c", &err));
}
