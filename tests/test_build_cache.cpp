// What a build keeps for the next (the GUI's edits): template expansions (expansion_cache.h) and compiled
// expressions (expression_cache.h). A build with
// them is the build without them: the same expanded tree, locations and messages included, and the same
// program, when an edit changes one instance (or a template) among many. What a build did not use is
// forgotten.
#include "build.h"
#include "document_io.h"
#include "expansion_cache.h"
#include "expression_cache.h"

#include <QtTest>

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

using namespace tp;

namespace {

bool sameBits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

// The same slots, the same expressions computing the same bits on random memories.
void expectSamePrograms(const Build& a, const Build& b) {
    QCOMPARE(a.program.slotNames, b.program.slotNames);
    QCOMPARE(a.program.exprs.size(), b.program.exprs.size());
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> d(-3, 3);
    std::vector<double> memory(a.program.slotNames.size());
    for (int round = 0; round < 20; ++round) {
        for (double& m : memory) m = round % 4 == 0 ? std::round(d(rng)) : d(rng);
        for (std::size_t e = 0; e < a.program.exprs.size(); ++e) {
            QCOMPARE(a.program.exprs[e].lowered().size(), b.program.exprs[e].lowered().size());
            QVERIFY(sameBits(a.program.exprs[e].eval(memory.data()), b.program.exprs[e].eval(memory.data())));
        }
    }
}

// `n` instances of a template that nests the built-in latch, and one that reports a problem each time it
// is expanded (a list argument used inside a text).
std::string templatedText(int n) {
    std::string y = R"(templates:
  guarded:
    args: {required: [child, limit]}
    nodes:
      $name: {type: sequence, children: [~check, ~held]}
      ~check: {type: condition, S: ~count < $limit, R: default}
      ~held: {type: t/latch, child: $child}
    vars: {~count: 0}
  listy:
    args: {required: [items]}
    nodes:
      $name: {type: condition, S: x > 0, R: default, comment: "of $items"}
nodes:
  root: {type: parallel, children: [odd)";
    for (int i = 0; i < n; ++i) y += ", g" + std::to_string(i);
    y += "]}\n  odd: {type: t/listy, items: [a, b]}\n";
    for (int i = 0; i < n; ++i) {
        const std::string I = std::to_string(i);
        y += "  g" + I + ": {type: t/guarded, child: c" + I + ", limit: " + I + "}\n";
        y += "  c" + I + ": {type: condition, S: x > " + I + ", R: default}\n";
    }
    return y;
}

BuildOptions withCache(ExpansionCache* e) {
    BuildOptions o;
    o.expand.cache = e;
    return o;
}

// The same expanded tree: its YAML, every node's place and instance, every message and where it points.
void expectSameTrees(const Build& a, const Build& b) {
    QCOMPARE(saveDocument(expandedDocument(a)), saveDocument(expandedDocument(b)));
    QCOMPARE(a.tree.nodes.size(), b.tree.nodes.size());
    for (std::size_t i = 0; i < a.tree.nodes.size(); ++i) {
        QCOMPARE(a.tree.nodes[i].name, b.tree.nodes[i].name);
        QCOMPARE(a.tree.nodes[i].loc.line, b.tree.nodes[i].loc.line);
        QCOMPARE(a.tree.nodes[i].loc.column, b.tree.nodes[i].loc.column);
        QCOMPARE(a.tree.nodes[i].instance, b.tree.nodes[i].instance);
        QCOMPARE(a.tree.nodes[i].children, b.tree.nodes[i].children);
    }
    QCOMPARE(a.tree.instances.size(), b.tree.instances.size());
    for (std::size_t k = 0; k < a.tree.instances.size(); ++k) {
        QCOMPARE(a.tree.instances[k].members, b.tree.instances[k].members);
        QCOMPARE(a.tree.instances[k].viewChildren, b.tree.instances[k].viewChildren);
        QVERIFY(a.tree.instances[k].viewArgs == b.tree.instances[k].viewArgs);
    }
    QCOMPARE(a.diags.all().size(), b.diags.all().size());
    for (std::size_t i = 0; i < a.diags.all().size(); ++i) {
        QCOMPARE(a.diags.all()[i].message, b.diags.all()[i].message);
        QCOMPARE(a.diags.all()[i].loc.line, b.diags.all()[i].loc.line);
        QCOMPARE(a.diags.all()[i].loc.column, b.diags.all()[i].loc.column);
    }
}

} // namespace

class TestBuildCache : public QObject {
    Q_OBJECT
  private slots:
    // Kept expressions are the compiled ones: the same slots made in the same order, the same code and
    // bits, every message where it was; a text that does not compile is compiled (and reported) each time.
    void anEditReusesTheCompiledExpressions() {
        std::string before = R"(vars: {x: 0}
nodes:
  root: {type: parallel, children: [a, b, c, m, bad, long]}
  a: {type: condition, S: x > 1 & undeclared_one < 2, F: __STATE__b = FAILURE, R: default}
  b: {type: condition, S: x > 1 & y < 2 | z > 3, R: default}
  c: {type: action, assign: {x: x + __STATE__a + undeclared_two}}
  m: {type: condition, S: x > 1 | y < 2 & z > 3, R: default}
  bad: {type: condition, S: x > > 1, R: default}
)";
        // The edit: a node before the others (every state slot moves), one more undeclared variable read
        // first, a text changed, one gone (b's S), one new; m's text warns about & and | each time.
        std::string after = R"(vars: {x: 0}
nodes:
  root: {type: parallel, children: [new, a, b, c, m, bad, long]}
  new: {type: condition, S: fresh > 0 & undeclared_two > 1, R: default}
  a: {type: condition, S: x > 1 & undeclared_one < 2, F: __STATE__b = FAILURE, R: default}
  b: {type: condition, S: x > 2, R: default}
  c: {type: action, assign: {x: x + __STATE__a + undeclared_two}}
  m: {type: condition, S: x > 1 | y < 2 & z > 3, R: default}
  bad: {type: condition, S: x > > 1, R: default}
)";
        // A chain of more names than the cache lists without a table.
        std::string chain = "v0";
        for (int i = 1; i < 40; ++i) chain += " + v" + std::to_string(i);
        const std::string longNode = "  long: {type: condition, S: " + chain + " > v3, R: default}\n";
        before += longNode;
        after += longNode;
        for (const bool strict : {false, true}) {
            ExpressionCache kept;
            BuildOptions opt;
            opt.strict = strict;
            BuildOptions cached = opt;
            cached.expressionCache = &kept;
            const auto first = buildFromText(before, "/tmp/exprs.yaml", cached);
            QCOMPARE(kept.hits(), std::size_t(0));
            const std::size_t compiled = kept.size();
            QCOMPARE(compiled, std::size_t(6)); // every text that compiled: not `x > > 1`
            expectSameTrees(*first, *buildFromText(before, "/tmp/exprs.yaml", opt));
            const auto edited = buildFromText(after, "/tmp/exprs.yaml", cached);
            const auto fresh = buildFromText(after, "/tmp/exprs.yaml", opt);
            QCOMPARE(kept.hits(), std::size_t(compiled - 1)); // all but b's S
            QVERIFY(edited->diags.errorCount() >= 1);         // `x > > 1`, again
            expectSameTrees(*edited, *fresh);
            expectSamePrograms(*edited, *fresh);
            for (std::size_t e = 0; e < fresh->program.exprs.size(); ++e)
                for (std::size_t i = 0; i < fresh->program.exprs[e].lowered().size(); ++i) {
                    QCOMPARE(edited->program.exprs[e].lowered()[i].op,
                             fresh->program.exprs[e].lowered()[i].op);
                    QCOMPARE(edited->program.exprs[e].lowered()[i].a, fresh->program.exprs[e].lowered()[i].a);
                }
            QCOMPARE(kept.size(), compiled + 1); // b's old S forgotten, the new two kept
        }
    }

    void anEditReusesTheExpansionsOfUnchangedInstances() {
        ExpansionCache expansions;
        const auto first = buildFromText(templatedText(30), "/tmp/cache.yaml", withCache(&expansions));
        QVERIFY(first->diags.errorCount() >= 1); // listy's
        QCOMPARE(expansions.hits(), std::size_t(0));
        QCOMPARE(expansions.size(), std::size_t(60)); // 30 guarded, 30 latches in them; not listy
        // The edit a user makes: one instance gets another limit and child, the rest is the same values.
        Document edited = *first->document;
        for (NodeDecl& d : edited.nodes)
            if (d.name == "g7") {
                d.body.set("limit", Value::scalar("70"));
                d.body.set("child", Value::scalar("c8"));
            } else if (d.name == "g8") {
                d.body.set("child", Value::scalar("c7"));
            }
        const auto cached = buildFromDocument(edited, withCache(&expansions));
        QCOMPARE(expansions.hits(), std::size_t(56)); // all but g7, g8 and their latches
        expectSameTrees(*cached, *buildFromDocument(edited));
        expectSamePrograms(*cached, *buildFromDocument(edited));
        QVERIFY(QString::fromStdString(saveDocument(expandedDocument(*cached))).contains("_g7_count < 70"));
        // A second build of the same: the unchanged instances are taken again (the edited ones too, unless
        // their values were copied rather than shared), and the result is still the same.
        const auto again = buildFromDocument(edited, withCache(&expansions));
        QVERIFY(expansions.hits() >= std::size_t(56 + 56));
        expectSameTrees(*again, *buildFromDocument(edited));
    }

    void anExpansionWithAMessageIsExpandedEachTime() {
        ExpansionCache expansions;
        const auto first = buildFromText(templatedText(2), "/tmp/cache.yaml", withCache(&expansions));
        const auto second = buildFromDocument(*first->document, withCache(&expansions));
        int listErrors = 0;
        for (const Diagnostic& d : second->diags.all())
            listErrors += d.message.find("list argument") != std::string::npos;
        QCOMPARE(listErrors, 1);
        expectSameTrees(*second, *buildFromDocument(*first->document));
    }

    // A message that comes from binding the arguments (a default that uses a list argument inside a text),
    // not from the substitution of the nodes: the expansion is not kept either, so it comes back.
    void aMessageOfTheArgumentsComesBackToo() {
        const std::string y = R"(templates:
  labelled:
    args: {required: [items], optional: {label: "of $items"}}
    nodes:
      $name: {type: condition, S: x > 0, R: default}
nodes:
  root: {type: parallel, children: [a, b]}
  a: {type: t/labelled, items: [p, q]}
  b: {type: t/labelled, items: [r]}
)";
        ExpansionCache expansions;
        const auto first = buildFromText(y, "/tmp/cache.yaml", withCache(&expansions));
        const auto count = [](const Build& b) {
            int n = 0;
            for (const Diagnostic& d : b.diags.all())
                n += d.message.find("list argument") != std::string::npos;
            return n;
        };
        QVERIFY(count(*first) >= 2); // each instance's (today the fixed point of defaults reports it twice)
        const auto second = buildFromDocument(*first->document, withCache(&expansions));
        QCOMPARE(count(*second), count(*first));
        QCOMPARE(expansions.hits(), std::size_t(0));
        expectSameTrees(*second, *buildFromDocument(*first->document));
    }

    void aTemplateChangedIsExpandedAgain() {
        ExpansionCache expansions;
        const auto first = buildFromText(templatedText(5), "/tmp/cache.yaml", withCache(&expansions));
        Document edited = *first->document;
        for (TemplateDecl& t : edited.templates)
            if (t.name == "guarded")
                t.body.find("nodes")->find("~check")->set("S", Value::scalar("~count < $limit + 1"));
        const auto cached = buildFromDocument(edited, withCache(&expansions));
        // Nothing taken: the latches inside come from guarded's new expansion, new values.
        QCOMPARE(expansions.hits(), std::size_t(0));
        expectSameTrees(*cached, *buildFromDocument(edited));
        QVERIFY(
            QString::fromStdString(saveDocument(expandedDocument(*cached))).contains("_g3_count < 3 + 1"));
    }

    void whatABuildDidNotUseIsForgotten() {
        ExpansionCache expansions;
        buildFromText(templatedText(30), "/tmp/cache.yaml", withCache(&expansions));
        QCOMPARE(expansions.size(), std::size_t(60));
        buildFromText(templatedText(3), "/tmp/cache.yaml", withCache(&expansions));
        QCOMPARE(expansions.size(), std::size_t(6)); // g0..g2 and their latches, expanded anew
    }
};

QTEST_MAIN(TestBuildCache)
#include "test_build_cache.moc"
