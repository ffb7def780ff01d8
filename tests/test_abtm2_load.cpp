// ABTM-2's own example files load (the loader's part): `parent` as a template argument, `view_exclude` and
// the `view:` map of the hidden node, ABTM-2's import shapes and scripts resolved beside the file or from a
// folder above it, the `ros:` and `memory:` sections, a plain-list input file, the order of the variables.
// Everything stops before compilation: the JavaScript memory compiles these files' expressions.
#include "document_edit.h"
#include "document_io.h"
#include "dot_writer.h"
#include "expander.h"
#include "template_library.h"
#include "view_tree.h"

#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QtTest>

#include <fstream>
#include <memory>
#include <optional>
#include <string>

using namespace tp;

namespace {

// A path under ABTM-2's examples as the loader gives it: canonical (the loader resolves symbolic links).
std::string example(const std::string& rel) {
    static const QString root =
        QFileInfo(QStringLiteral(TREEPLATE_SHARED_EXAMPLES "/abtm2")).canonicalFilePath();
    return (root + QLatin1Char('/') + QString::fromStdString(rel)).toStdString();
}

void writeFile(const QString& path, const std::string& text) {
    QDir().mkpath(QFileInfo(path).absolutePath());
    std::ofstream(path.toStdString(), std::ios::binary) << text;
}

// A document taken through imports and expansion: what the loader and the expander make of it.
struct Loaded {
    std::optional<Document> doc;
    Library lib;
    Tree tree;
    Diagnostics diags;

    bool mentions(const std::string& text) const { return diags.formatAll().find(text) != std::string::npos; }
    const Diagnostic* find(const std::string& text) const {
        for (const auto& d : diags.all())
            if (d.message.find(text) != std::string::npos) return &d;
        return nullptr;
    }
    const TemplateInstance& instance(const std::string& name) const {
        return tree.instances.at(tree.instanceByName.at(name));
    }
    // Whether `name` is below the root.
    bool reachable(const std::string& name) const {
        for (int n = tree.find(name); n >= 0; n = tree.nodes[n].parent)
            if (n == tree.root) return true;
        return false;
    }
};

std::unique_ptr<Loaded> expand(std::optional<Document> doc, std::unique_ptr<Loaded> l) {
    l->doc = std::move(doc);
    if (!l->doc) return l;
    l->lib = buildLibrary(*l->doc, l->diags);
    l->tree = expandDocument(*l->doc, l->lib, l->diags);
    return l;
}
std::unique_ptr<Loaded> loadFile(const std::string& path) {
    auto l = std::make_unique<Loaded>();
    std::optional<Document> doc = loadDocumentFile(path, l->diags);
    return expand(std::move(doc), std::move(l));
}
std::unique_ptr<Loaded> loadText(const std::string& text, const std::string& path = "test.yaml") {
    auto l = std::make_unique<Loaded>();
    std::optional<Document> doc = parseDocument(text, path, l->diags);
    return expand(std::move(doc), std::move(l));
}

std::string keys(const Value& map) {
    std::string out;
    for (const auto& e : map.entries()) out += (out.empty() ? "" : " ") + e.key;
    return out;
}

const VariableDecl* variable(const std::vector<VariableDecl>& vars, const std::string& name) {
    for (const auto& v : vars)
        if (v.name == name) return &v;
    return nullptr;
}

const char* const kLatchWithParent = R"(templates:
  latch:
    args: {required: [child, parent]}
    nodes:
      $name: {parent: $parent, type: skipper, children: [~mask, $child]}
      ~mask: {parent: $name, type: condition, S: __STATE__$child = 1, F: __STATE__$child = 2, R: default}
    children: [$child]
nodes:
  root: {parent: "", type: sequence, children: [A, V]}
  A: {parent: root, type: condition, S: 1}
  V: {parent: root, type: t/latch, child: B}
  B: {parent: V, type: action, assign: {c: 1}}
)";

} // namespace

class TestAbtm2Load : public QObject {
    Q_OBJECT
  private slots:
    void parentIsAnArgument();
    void editsKeepTheParentArgument();
    void testYamlExpands();
    void viewExcludeLeavesArgumentsOut();
    void viewMapIsWhatTheHiddenNodeShows();
    void templatesYamlLoadsAsALibrary();
    void realTemplatesShapeTheHiddenView();
    void importsFromAFolderAbove();
    void nodesYamlFindsItsImportFromAnAncestor();
    void guideYamlImportsYamlUnderMemory();
    void scriptsAreResolvedAndRead();
    void scriptLimitAndDuplicates();
    void rosSectionDeclaresScopes();
    void rosOfAnImportedFile();
    void memoryKeyReadSavedRefused();
    void abtm2FilesKeepTheirSectionsOnSave_data();
    void abtm2FilesKeepTheirSectionsOnSave();
    void plainListIsAnInputFile();
    void variablesInLoadOrder();
};

// `parent` is at once the instance's parent field and the argument its template forwards.
void TestAbtm2Load::parentIsAnArgument() {
    auto l = loadText(kLatchWithParent);
    QVERIFY2(!l->diags.hasErrors() && l->diags.empty(), l->diags.formatAll().c_str());
    const TreeNode& v = l->tree.nodes[l->tree.find("V")];
    QCOMPARE(v.type, NodeType::Skipper);
    QCOMPARE(v.fields.find("parent")->text(), std::string("root"));
    QCOMPARE(l->tree.nodes[l->tree.find("_V_mask")].fields.find("parent")->text(), std::string("V"));
    QVERIFY(l->reachable("B"));
    QCOMPARE(keys(l->instance("V").args), std::string("parent child")); // as written
    QCOMPARE(keys(l->instance("V").viewArgs), std::string("child"));    // the edge shows the parent
    // Without it the instance misses a required argument, as any other.
    std::string without = kLatchWithParent;
    without.erase(without.find("parent: root, type: t/latch"), std::string("parent: root, ").size());
    auto missing = loadText(without);
    QVERIFY(missing->mentions("misses the required argument `parent`"));
    // The other fields of every node stay reserved.
    auto reserved =
        loadText("templates:\n  t:\n    args: {required: [hide]}\n    nodes: {$name: {type: action}}\n"
                 "nodes:\n  x: {type: t/t, hide: 1}\n");
    QVERIFY(reserved->mentions("`hide` cannot be an argument name"));
}

// The structured edits treat a `parent` argument as the `parent` field it also is: it follows the tree.
void TestAbtm2Load::editsKeepTheParentArgument() {
    Diagnostics d;
    std::optional<Document> doc = parseDocument(kLatchWithParent, "test.yaml", d);
    std::string why;
    QVERIFY2(renameNode(*doc, "root", "top", &why), why.c_str());
    QCOMPARE(doc->findNode("V")->body.find("parent")->text(), std::string("top"));
    QVERIFY(!setField(doc->nodes, "V", "parent", Value::scalar("A"), &why));
    QVERIFY2(why.find("follows the tree") != std::string::npos, why.c_str());
    Document inlined = *doc;
    QVERIFY2(inlineInstance(inlined, "V", &why), why.c_str());
    for (const Document* each : {&*doc, &inlined}) {
        Diagnostics e;
        Library lib = buildLibrary(*each, e);
        Tree tree = expandDocument(*each, lib, e);
        QVERIFY2(e.empty(), e.formatAll().c_str());
        const TreeNode& v = tree.nodes[tree.find("V")];
        QCOMPARE(v.type, NodeType::Skipper);
        QCOMPARE(v.fields.find("parent")->text(), std::string("top"));
        QCOMPARE(tree.nodes[tree.find("B")].parent, tree.find("V"));
        QCOMPARE(v.parent, tree.find("top"));
    }
    QCOMPARE(inlined.findNode("V")->type(), std::string("skipper"));
}

void TestAbtm2Load::testYamlExpands() {
    auto l = loadFile(example("test/io/test.yaml"));
    QVERIFY2(l->diags.errorCount() == 0, l->diags.formatAll().c_str());
    QVERIFY2(!l->mentions("not reachable"), l->diags.formatAll().c_str());
    QVERIFY(!l->mentions("unknown top-level section"));
    QVERIFY(l->reachable("B"));
    const int v = l->tree.find("V");
    QCOMPARE(l->tree.nodes[v].type, NodeType::Skipper);
    QCOMPARE(l->tree.nodes[l->tree.find("B")].parent, v); // V's skipper: ~mask, then its child B
    QCOMPARE(l->tree.nodes[l->tree.nodes[v].children.at(0)].name, std::string("_V_mask"));
    QCOMPARE(keys(l->instance("V").viewArgs), std::string("child"));
    // ~mask is itself a t/condition with the template's S and F, its `parent` forwarded.
    QCOMPARE(keys(l->instance("_V_mask").args), std::string("parent S F"));
    QCOMPARE(keys(l->instance("_V_mask").viewArgs), std::string("S F"));
    // Its ros publishers are outputs.
    const VariableDecl* tree = variable(l->tree.variables, "__DOT_TREE_ROS_MSG__");
    QVERIFY(tree);
    QCOMPARE(tree->scope, std::string("output"));
}

void TestAbtm2Load::viewExcludeLeavesArgumentsOut() {
    auto l = loadText(R"(templates:
  under_args:
    args: {required: [children, label], optional: {mode: fast}, view_exclude: [children]}
    nodes: {$name: {type: sequence, children: $children}}
    children: $children
  top_level:
    args: {required: [child, note]}
    view_exclude: [note]
    nodes: {$name: {type: selector, children: [$child]}}
    children: [$child]
nodes:
  root: {type: sequence, children: [a, b]}
  a: {type: t/under_args, children: [x, y], label: first, color: red}
  b: {type: t/top_level, child: z, note: hidden}
  x: {type: condition, S: 1}
  y: {type: condition, S: 1}
  z: {type: condition, S: 1}
)");
    QVERIFY2(l->diags.empty(), l->diags.formatAll().c_str());
    QCOMPARE(keys(l->instance("a").args), std::string("children label color")); // the Inspector's
    QCOMPARE(keys(l->instance("a").viewArgs), std::string("label"));            // defaults are not shown
    QCOMPARE(keys(l->instance("b").viewArgs), std::string("child"));
    // The hidden node's label in DOT is made of viewArgs.
    const std::string dot = writeDot(l->tree, buildViewTree(l->tree, ViewOptions::initial(l->tree)));
    QVERIFY2(dot.find("label: first") != std::string::npos, dot.c_str());
    QVERIFY(dot.find("children: [x, y]") == std::string::npos);
    QVERIFY(dot.find("note: hidden") == std::string::npos);
    // A malformed one is reported.
    auto bad =
        loadText("templates:\n  t:\n    args: {view_exclude: [[a]]}\n    nodes: {$name: {type: action}}\n"
                 "nodes:\n  x: {type: t/t}\n");
    QVERIFY(bad->mentions("`view_exclude` is a list of argument names"));
}

void TestAbtm2Load::viewMapIsWhatTheHiddenNodeShows() {
    auto l = loadText(R"(templates:
  check:
    args: {optional: {S: default, F: default}}
    nodes:
      $name:
        type: condition
        S: $S
        F: $F
        view: {when: $S, named: $name}
nodes:
  root: {type: sequence, children: [c, d]}
  c: {type: t/check, S: x = 1}
  d: {type: t/check, S: x = 2, view: {own: yes}}
)");
    QVERIFY2(l->diags.empty(), l->diags.formatAll().c_str());
    const Value& view = l->instance("c").viewArgs;
    QCOMPARE(keys(view), std::string("when named"));
    QCOMPARE(view.find("when")->text(), std::string("x = 1")); // substituted
    QCOMPARE(view.find("named")->text(), std::string("c"));
    QCOMPARE(keys(l->instance("c").args), std::string("S"));
    QCOMPARE(keys(l->instance("d").viewArgs), std::string("own")); // the instance's own `view:` wins
    // `view` is a view field of the primary node: it runs as a condition, with its S and F.
    const TreeNode& c = l->tree.nodes[l->tree.find("c")];
    QCOMPARE(c.type, NodeType::Condition);
    QCOMPARE(c.fields.find("S")->text(), std::string("x = 1"));
}

void TestAbtm2Load::templatesYamlLoadsAsALibrary() {
    auto l = loadFile(example("test/io/autoreload/templates.yaml"));
    QVERIFY2(l->diags.errorCount() == 0, l->diags.formatAll().c_str());
    QVERIFY2(!l->mentions("view_exclude"), l->diags.formatAll().c_str());
    QVERIFY(!l->mentions("unknown top-level section"));
    QVERIFY(l->doc->findTemplate("control_latches_simple"));
    QVERIFY(l->tree.nodes.empty());
    // Its `ros:` section declares the clock a subscriber writes: an input.
    const VariableDecl* clock = variable(l->tree.variables, "clock");
    QVERIFY(clock);
    QCOMPARE(clock->scope, std::string("input"));
    QCOMPARE(clock->initial, std::string("ROS.rosgraph_msgs.Clock()"));
}

// ABTM-2's templates.yaml used from a tree: `view:` maps and `view_exclude` shape the hidden nodes.
void TestAbtm2Load::realTemplatesShapeTheHiddenView() {
    QTemporaryDir dir;
    const QString main = dir.filePath("main.yaml");
    writeFile(main, "import: [" + example("test/io/autoreload/templates.yaml") + R"(]
nodes:
  root: {type: t/control_latches_simple, control_type: sequence, children: [l, e]}
  l: {type: t/latch, child: c}
  c: {type: condition, expr: x > 1, true_state: S, false_state: F}
  e: {type: t/tick_every, child: a, period_secs: 2, time_var: time}
  a: {type: action, assign: {y: 1}}
)");
    auto l = loadFile(main.toStdString());
    QVERIFY2(l->diags.errorCount() == 0, l->diags.formatAll().c_str());
    QCOMPARE(keys(l->instance("root").args), std::string("control_type children"));
    QCOMPARE(keys(l->instance("root").viewArgs), std::string("control_type")); // view_exclude: [children]
    const Value& mask = l->instance("_l_mask").viewArgs; // a t/condition: its $name node's `view: {S, F}`
    QCOMPARE(keys(mask), std::string("S F"));
    QCOMPARE(mask.find("S")->text(), std::string("__STATE__c == SUCCESS"));
    QCOMPARE(keys(l->instance("e").viewArgs), std::string("delay"));
    QCOMPARE(l->instance("e").viewArgs.find("delay")->text(), std::string("2"));
}

// A relative import is looked for beside the file, then from each folder above it.
void TestAbtm2Load::importsFromAFolderAbove() {
    QTemporaryDir dir;
    writeFile(dir.filePath("lib/t.yaml"), "templates:\n  inv:\n    args: {required: [child]}\n"
                                          "    nodes: {$name: {type: selector, children: [$child]}}\n");
    writeFile(dir.filePath("lib/near.yaml"), "vars: {near: 1}\n");
    writeFile(dir.filePath("a/b/lib/near.yaml"), "vars: {nearest: 1}\n");
    const QString main = dir.filePath("a/b/main.yaml");
    writeFile(main, "import: [lib/t.yaml, lib/near.yaml]\nnodes:\n  n: {type: t/inv, child: c}\n"
                    "  c: {type: condition, S: 1}\n");
    auto l = loadFile(main.toStdString());
    QVERIFY2(l->diags.errorCount() == 0, l->diags.formatAll().c_str());
    QVERIFY(l->lib.templates.find("inv"));
    QVERIFY(variable(l->tree.variables, "nearest")); // beside the file first
    QVERIFY(!variable(l->tree.variables, "near"));
    const Diagnostic* w = l->find("import `lib/t.yaml` is not beside this file");
    QVERIFY2(w, l->diags.formatAll().c_str());
    QCOMPARE(w->severity, Severity::Warning);
    QCOMPARE(w->loc.line, 1);
    QCOMPARE(w->loc.column, 10);
    const std::string used = QFileInfo(dir.filePath("lib/t.yaml")).canonicalFilePath().toStdString();
    const std::string from = QFileInfo(dir.path()).canonicalFilePath().toStdString();
    QVERIFY2(w->message.find("using `" + used + "` (found from the folder `" + from + "`)") !=
                 std::string::npos,
             w->message.c_str());
    QCOMPARE(l->lib.importedFiles.front(), used);
    // Found nowhere: the error names the place beside the file.
    writeFile(main, "import: [nowhere.yaml]\nnodes:\n  c: {type: condition, S: 1}\n");
    auto missing = loadFile(main.toStdString());
    const std::string beside = QFileInfo(dir.path()).canonicalFilePath().toStdString() + "/a/b/nowhere.yaml";
    QVERIFY2(missing->mentions(
                 "main.yaml:1:10: error: cannot import `nowhere.yaml`: not found beside this file (`" +
                 beside + "`) nor from any folder above it"),
             missing->diags.formatAll().c_str());
}

void TestAbtm2Load::nodesYamlFindsItsImportFromAnAncestor() {
    auto l = loadFile(example("test/io/autoreload/nodes.yaml"));
    const std::string templates = example("test/io/autoreload/templates.yaml");
    QVERIFY2(!l->lib.importedFiles.empty() && l->lib.importedFiles.front() == templates,
             l->diags.formatAll().c_str());
    const Diagnostic* w = l->find("import `../test/io/autoreload/templates.yaml` is not beside this file");
    QVERIFY2(w, l->diags.formatAll().c_str());
    QCOMPARE(w->severity, Severity::Warning);
    QCOMPARE(w->loc.line, 9);
    QVERIFY2(w->message.find("using `" + templates + "` (found from the folder `" + example("test") + "`)") !=
                 std::string::npos,
             w->message.c_str());
    // Its templates are there now: no `unknown template`, no `cannot import`.
    QVERIFY2(!l->mentions("unknown template") && !l->mentions("cannot import"), l->diags.formatAll().c_str());
    QVERIFY(!l->mentions("is not supported and is ignored"));
    QVERIFY(!l->mentions("unknown top-level section"));
    // Its scripts are not in this folder nor above it: each is a warning, and listed with an empty path.
    QCOMPARE(l->lib.scripts.size(), std::size_t(3));
    QCOMPARE(l->lib.scripts[0].written, std::string("../src/core/memory/js/duktape/memory_duktape.js"));
    QVERIFY(l->lib.scripts[0].path.empty());
    QVERIFY(l->mentions("script `../src/core/memory/js/duktape/memory_duktape.js` not found (tried " +
                        example("test/io/src/core/memory/js/duktape/memory_duktape.js") + ", "));
    QVERIFY(l->lib.memoryImport.known());
    QCOMPARE(l->lib.memoryImport.line, 2);
    // The expansion fails only where the JavaScript memory is needed (compiled later).
    QVERIFY2(l->diags.errorCount() == 0, l->diags.formatAll().c_str());
}

void TestAbtm2Load::guideYamlImportsYamlUnderMemory() {
    auto l = loadFile(example("examples/guide.yaml"));
    QCOMPARE(l->lib.importedFiles.size(), std::size_t(1)); // and `this`, the file itself
    QCOMPARE(l->lib.importedFiles.front(), example("test/io/autoreload/templates.yaml"));
    QVERIFY2(!l->mentions("is not beside this file"), l->diags.formatAll().c_str()); // beside: ../test/...
    QVERIFY2(!l->mentions("unknown template"), l->diags.formatAll().c_str());
    QVERIFY(!l->mentions("is not supported and is ignored"));
    QVERIFY(!l->mentions("unknown key `reload`"));
    QCOMPARE(l->lib.scripts.size(), std::size_t(3));
    QCOMPARE(l->lib.memoryImport.line, 9);
    QVERIFY2(l->diags.errorCount() == 0, l->diags.formatAll().c_str());
    // Its action client's variables: goal, cancel and goal_id are sent, feedback, result and status read.
    const VariableDecl* goal = variable(l->tree.variables, "move_base_goal");
    const VariableDecl* status = variable(l->tree.variables, "move_base_status");
    QVERIFY(goal && status);
    QCOMPARE(goal->scope, std::string("output"));
    QCOMPARE(status->scope, std::string("input"));
    QCOMPARE(variable(l->tree.variables, "move_base_goal_id")->scope, std::string("output"));
    QCOMPARE(variable(l->tree.variables, "move_base_feedback")->scope, std::string("input"));
    QCOMPARE(variable(l->tree.variables, "b")->scope, std::string("input"));         // `type: sub`
    QCOMPARE(variable(l->tree.variables, "test_str")->scope, std::string("output")); // `type: pub`
    // 1.yaml lists the same import at the top level of `import`, beside it too.
    auto one = loadFile(example("examples/1.yaml"));
    QCOMPARE(one->lib.importedFiles.size(), std::size_t(1));
    QVERIFY2(!one->mentions("is not beside this file") && !one->mentions("unknown top-level"),
             one->diags.formatAll().c_str());
}

void TestAbtm2Load::scriptsAreResolvedAndRead() {
    QTemporaryDir dir;
    writeFile(dir.filePath("js/base.js"), "function base() {}\n");
    writeFile(dir.filePath("proj/js/own.js"), "var own = 1;\n");
    writeFile(dir.filePath("proj/lib.yaml"), "import:\n  memory:\n    scripts: [js/own.js, js/lib.js]\n"
                                             "templates: {}\n");
    writeFile(dir.filePath("proj/js/lib.js"), "var lib = 1;\n");
    const QString main = dir.filePath("proj/main.yaml");
    writeFile(main, R"(import:
  memory:
    scripts: [js/own.js, js/base.js, js/none.js]
    reload: yes
    colour: red
  yaml: [lib.yaml, this]
nodes:
  c: {type: condition, S: 1}
)");
    auto l = loadFile(main.toStdString());
    QVERIFY2(l->diags.errorCount() == 0, l->diags.formatAll().c_str());
    // The document's scripts first, then the import's; js/own.js once.
    QCOMPARE(l->lib.scripts.size(), std::size_t(4));
    const std::string root = QFileInfo(dir.path()).canonicalFilePath().toStdString();
    QCOMPARE(l->lib.scripts[0].path, root + "/proj/js/own.js");
    QCOMPARE(l->lib.scripts[0].source, std::string("var own = 1;\n"));
    QCOMPARE(l->lib.scripts[0].loc.line, 3);
    QCOMPARE(l->lib.scripts[0].loc.column, 15);
    QCOMPARE(l->lib.scripts[1].path, root + "/js/base.js"); // from the folder above
    QCOMPARE(l->lib.scripts[1].source, std::string("function base() {}\n"));
    QVERIFY(l->mentions("script `js/base.js` is not beside this file; using `" + root +
                        "/js/base.js` (found from the folder `" + root + "`)"));
    QCOMPARE(l->lib.scripts[2].written, std::string("js/none.js"));
    QVERIFY(l->lib.scripts[2].path.empty());
    QVERIFY(l->lib.scripts[2].source.empty());
    const Diagnostic* none = l->find("script `js/none.js` not found");
    QVERIFY(none);
    QCOMPARE(none->severity, Severity::Warning);
    QVERIFY2(none->message.find("(tried " + root + "/proj/js/none.js, " + root + "/js/none.js, ") !=
                 std::string::npos,
             none->message.c_str());
    QVERIFY(none->message.find("); it is not loaded") != std::string::npos);
    QCOMPARE(l->lib.scripts[3].path, root + "/proj/js/lib.js");
    QVERIFY(l->mentions("unknown key `colour` in `import.memory`"));
    QVERIFY(!l->mentions("unknown key `reload`"));
    QCOMPARE(l->lib.memoryImport.line, 2); // the document's, not lib.yaml's
    QCOMPARE(*l->lib.memoryImport.file, main.toStdString());
}

void TestAbtm2Load::scriptLimitAndDuplicates() {
    QTemporaryDir dir;
    {
        std::ofstream big(dir.filePath("big.js").toStdString(), std::ios::binary);
        big << std::string((16u << 20) + 1, ' ');
    }
    writeFile(dir.filePath("ok.js"), "1;\n");
    const QString main = dir.filePath("main.yaml");
    writeFile(
        main,
        "import: {memory: {scripts: [ok.js, big.js, ./ok.js]}}\nnodes:\n  c: {type: condition, S: 1}\n");
    auto l = loadFile(main.toStdString());
    const Diagnostic* big =
        l->find("script `big.js` is larger than 16 MB (16777217 bytes); it is not loaded");
    QVERIFY2(big && big->severity == Severity::Error, l->diags.formatAll().c_str());
    QCOMPARE(l->diags.errorCount(), 1);
    QCOMPARE(l->lib.scripts.size(), std::size_t(1)); // ok.js once; big.js not loaded
    QCOMPARE(l->lib.scripts[0].source, std::string("1;\n"));
    // A document without `import.memory`.
    auto none = loadText("nodes:\n  c: {type: condition, S: 1}\n");
    QVERIFY(!none->lib.memoryImport.known());
    QVERIFY(none->lib.scripts.empty());
}

void TestAbtm2Load::rosSectionDeclaresScopes() {
    auto l = loadText(R"(vars: {a: 1, c: 2}
variables: {output: [a]}
ros:
  /a: {type: subscriber, var: a, msg: std_msgs/Float32}
  /b: {type: sub, var: b, msg: std_msgs/Float32}
  /c: {type: pub, var: c, msg: std_msgs/Float32}
  /d: {type: publisher, msg: std_msgs/Float32}
  /e: {type: radio, var: e}
  mb:
    type: sac
    server: /move_base
    goal: g
    feedback: f
    cancel: x
    result: r
    goal_id: i
    status: s
nodes:
  n: {type: condition, S: a + b + c}
)");
    QVERIFY2(l->diags.errorCount() == 0, l->diags.formatAll().c_str());
    QVERIFY(!l->mentions("unknown top-level section"));
    const auto& vars = l->tree.variables;
    QCOMPARE(variable(vars, "a")->scope, std::string("output")); // declared with a scope already
    QCOMPARE(variable(vars, "a")->initial, std::string(""));     // `variables:` first, then vars
    QCOMPARE(variable(vars, "b")->scope, std::string("input"));
    QCOMPARE(variable(vars, "b")->initial, std::string("")); // declared only by `ros:`: starts at 0
    QCOMPARE(variable(vars, "b")->loc.line, 5);
    QCOMPARE(variable(vars, "c")->scope, std::string("output"));
    QCOMPARE(variable(vars, "c")->initial, std::string("2"));
    for (const char* out : {"g", "x", "i"}) QCOMPARE(variable(vars, out)->scope, std::string("output"));
    for (const char* in : {"f", "r", "s"}) QCOMPARE(variable(vars, in)->scope, std::string("input"));
    QVERIFY(!variable(vars, "e"));
    QVERIFY(l->mentions("ros topic `/d` has no `var`"));
    QVERIFY(l->mentions("ros entry `/e` has the unknown type `radio`"));
    int bs = 0;
    for (const auto& v : vars) bs += v.name == "b";
    QCOMPARE(bs, 1);
}

// Variables from an imported file's `ros:` count as that file's, as its `vars` do.
void TestAbtm2Load::rosOfAnImportedFile() {
    QTemporaryDir dir;
    writeFile(dir.filePath("lib.yaml"),
              "ros:\n  /clock: {type: subscriber, var: clock, msg: rosgraph_msgs/Clock}\n");
    const QString main = dir.filePath("main.yaml");
    writeFile(main, "import: [lib.yaml]\nnodes:\n  c: {type: condition, S: clock > 1}\n");
    auto l = loadFile(main.toStdString());
    QVERIFY2(l->diags.empty(), l->diags.formatAll().c_str());
    const VariableDecl* clock = variable(l->lib.importedVariables, "clock");
    QVERIFY(clock);
    QCOMPARE(clock->scope, std::string("input"));
    QVERIFY(clock->loc.file && QString::fromStdString(*clock->loc.file).endsWith("lib.yaml"));
    QVERIFY(variable(l->tree.variables, "clock"));
}

void TestAbtm2Load::memoryKeyReadSavedRefused() {
    const std::string text = "vars: {a: 1}\nmemory: javascript\nnodes:\n  c: {type: condition, S: a}\n";
    Diagnostics d;
    std::optional<Document> doc = parseDocument(text, "m.yaml", d);
    QVERIFY2(d.empty(), d.formatAll().c_str());
    QCOMPARE(doc->memory.text(), std::string("javascript"));
    const std::string saved = saveDocument(*doc);
    const std::size_t memory = saved.find("\nmemory: javascript\n"); // kept in its place
    QVERIFY2(saved.find("vars:") < memory && memory < saved.find("nodes:"), saved.c_str());
    Diagnostics d2;
    std::optional<Document> again = parseDocument(saved, "m.yaml", d2);
    QVERIFY(again && *again == *doc);
    Document numeric = *doc;
    numeric.memory = Value::scalar("numeric");
    QVERIFY(!(numeric == *doc));
    QVERIFY(parseDocument("memory: numeric\nnodes:\n  c: {type: condition, S: 1}\n", "n.yaml", d2));
    QVERIFY2(d2.empty(), d2.formatAll().c_str());
    // A new document gets it in the canonical place, after `import`.
    Document fresh;
    fresh.memory = Value::scalar("numeric");
    fresh.imports = Value::list();
    fresh.imports.push(Value::scalar("lib.yaml"));
    QCOMPARE(saveDocument(fresh), std::string("import: [lib.yaml]\n\nmemory: numeric\n"));
    // Anything else is an error at the value.
    // (`memory:` with nothing: at the key)
    for (const auto& [bad, column] :
         {std::pair{"memory: lua\n", 9}, {"memory: [javascript]\n", 9}, {"memory:\n", 1}}) {
        Diagnostics e;
        std::optional<Document> refused =
            parseDocument(std::string(bad) + "nodes:\n  c: {type: condition, S: 1}\n", "bad.yaml", e);
        QVERIFY(refused);
        QCOMPARE(e.errorCount(), 1);
        QCOMPARE(e.all()[0].message, std::string("`memory` must be `javascript` or `numeric`"));
        QCOMPARE(e.all()[0].loc.line, 1);
        QCOMPARE(e.all()[0].loc.column, column);
    }
}

void TestAbtm2Load::abtm2FilesKeepTheirSectionsOnSave_data() {
    QTest::addColumn<QString>("file");
    for (const char* f : {"examples/guide.yaml", "examples/1.yaml", "test/io/test.yaml", "test/io/input.yaml",
                          "test/io/autoreload/nodes.yaml", "test/io/autoreload/templates.yaml"})
        QTest::newRow(f) << QString::fromLatin1(f);
}

void TestAbtm2Load::abtm2FilesKeepTheirSectionsOnSave() {
    QFETCH(QString, file);
    Diagnostics d;
    std::optional<Document> doc = loadDocumentFile(example(file.toStdString()), d);
    QVERIFY(doc);
    QVERIFY2(!d.hasErrors(), d.formatAll().c_str());
    QVERIFY(doc->extra.empty()); // ros is a section of its own now
    const std::string saved = saveDocument(*doc);
    Diagnostics d2;
    std::optional<Document> again = parseDocument(saved, "saved.yaml", d2);
    QVERIFY(again);
    QVERIFY(*again == *doc);
    QCOMPARE(again->sectionOrder, doc->sectionOrder);
    QCOMPARE(saveDocument(*again), saved);
}

void TestAbtm2Load::plainListIsAnInputFile() {
    const std::string input = example("test/io/input.yaml");
    Diagnostics d;
    std::optional<Document> doc = loadDocumentFile(input, d);
    QVERIFY(doc);
    QVERIFY2(d.empty(), d.formatAll().c_str());
    QVERIFY(!doc->hasNodes && doc->nodes.empty() && doc->templates.empty());
    QCOMPARE(doc->samples.items().size(), std::size_t(3));
    QCOMPARE(doc->samples.items()[2].find("a")->text(), std::string("2"));
    std::optional<Value> samples = loadSamplesFile(input, d);
    QVERIFY(samples && *samples == doc->samples);
    auto output = loadFile(example("test/io/output.yaml"));
    QVERIFY2(output->diags.empty(), output->diags.formatAll().c_str());
    QVERIFY(output->doc->samples.isList() && output->tree.nodes.empty());
    // A list that is not of samples is still no document.
    Diagnostics e;
    parseDocument("- a\n- b\n", "l.yaml", e);
    QVERIFY(e.formatAll().find("the top level must be a map") != std::string::npos);
}

// Imported files' variables in load order, then the document's own, then the templates' `vars` as they
// expand: the JavaScript memory evaluates initial values in this order.
void TestAbtm2Load::variablesInLoadOrder() {
    QTemporaryDir dir;
    writeFile(dir.filePath("deep.yaml"), "vars: {deep: 1}\n");
    writeFile(dir.filePath("lib.yaml"), "import: [deep.yaml]\nvars: {lib: 2}\ntemplates:\n  timer:\n"
                                        "    args: {required: [time_var]}\n    vars: {~start: $time_var}\n"
                                        "    nodes: {$name: {type: action, assign: {~start: $time_var}}}\n");
    writeFile(dir.filePath("other.yaml"), "vars: {other: 3}\n");
    const QString main = dir.filePath("main.yaml");
    writeFile(main, "import: {yaml: [lib.yaml, this, other.yaml]}\nvars: {time: 4}\nnodes:\n"
                    "  r: {type: sequence, children: [t1, t2]}\n  t1: {type: t/timer, time_var: time}\n"
                    "  t2: {type: t/timer, time_var: time}\n");
    auto l = loadFile(main.toStdString());
    QVERIFY2(l->diags.empty(), l->diags.formatAll().c_str());
    std::string names;
    for (const auto& v : l->tree.variables) names += (names.empty() ? "" : " ") + v.name;
    QCOMPARE(names, std::string("deep lib other time _t1_start _t2_start"));
    QCOMPARE(l->tree.variables.back().initial, std::string("time"));
}

QTEST_APPLESS_MAIN(TestAbtm2Load)
#include "test_abtm2_load.moc"
