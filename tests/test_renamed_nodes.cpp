// core/renamed_nodes: which nodes a change renamed, so that breakpoints and the view follow them. A rename
// (of a leaf, of a templated node with its members) is found; a deletion, a new node of another type, or
// names that only trade places are not renames.
#include "build.h"
#include "renamed_nodes.h"

#include <QtTest>

#include <map>

using namespace tp;

namespace {

using Renames = std::map<std::string, std::string>;

Renames renamesBetween(const std::string& before, const std::string& after) {
    auto a = buildFromText(before, "/tmp/before.yaml");
    auto b = buildFromText(after, "/tmp/after.yaml");
    const auto found = renamedNodes(a->tree, b->tree);
    return Renames(found.begin(), found.end());
}

const char* kLatch = R"(nodes:
  example: {type: t/latch, child: c}
  c: {type: condition, S: x = 1, F: x = 2, R: default}
)";

} // namespace

class TestRenamedNodes : public QObject {
    Q_OBJECT
  private slots:
    void aLeafRenamed() {
        const std::string after =
            QString(kLatch).replace("child: c}", "child: ready}").replace("  c:", "  ready:").toStdString();
        QCOMPARE(renamesBetween(kLatch, after), (Renames{{"c", "ready"}}));
        QCOMPARE(renamesBetween(after, kLatch), (Renames{{"ready", "c"}})); // undo
    }

    void aTemplatedNodeRenamedWithItsMembers() {
        const std::string after = QString(kLatch).replace("example:", "remember:").toStdString();
        const Renames r = renamesBetween(kLatch, after);
        QCOMPARE(r.at("example"), std::string("remember"));
        QVERIFY(r.size() >= 2); // its generated mask too
        for (const auto& [was, is] : r) QVERIFY2(was != "c", was.c_str());
    }

    void deletionAndReplacementAreNotRenames() {
        const char* three = "nodes:\n  root: {type: sequence, children: [a, b, c]}\n"
                            "  a: {type: action, assign: {x: 1}}\n  b: {type: action, assign: {x: 2}}\n"
                            "  c: {type: action, assign: {x: 3}}\n";
        const char* deleted = "nodes:\n  root: {type: sequence, children: [a, c]}\n"
                              "  a: {type: action, assign: {x: 1}}\n  c: {type: action, assign: {x: 3}}\n";
        QCOMPARE(renamesBetween(three, deleted), Renames{});
        // b replaced by a condition d at its place: another node, not b renamed.
        const char* replaced = "nodes:\n  root: {type: sequence, children: [a, d, c]}\n"
                               "  a: {type: action, assign: {x: 1}}\n  d: {type: condition, S: x = 1}\n"
                               "  c: {type: action, assign: {x: 3}}\n";
        QCOMPARE(renamesBetween(three, replaced), Renames{});
        // a and c trade places: both names are still there.
        const char* swapped = "nodes:\n  root: {type: sequence, children: [c, b, a]}\n"
                              "  a: {type: action, assign: {x: 1}}\n  b: {type: action, assign: {x: 2}}\n"
                              "  c: {type: action, assign: {x: 3}}\n";
        QCOMPARE(renamesBetween(three, swapped), Renames{});
    }
};

QTEST_MAIN(TestRenamedNodes)
#include "test_renamed_nodes.moc"
