// Tree layout: Graphviz dot and the tidy tree, checked against the same geometric rules; wide nodes wrapped.
#include "layout.h"
#include "layout_test_trees.h"
#include "layout_wrap.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

using tp::LayoutInput;
using tp::LayoutPoint;
using tp::LayoutResult;

namespace {

// Graphviz rounds to whole points and works in inches: allow a little slack.
constexpr double kTolerance = 1.5;

LayoutResult run(bool dot, const LayoutInput& in) {
    return dot ? tp::layoutWithDot(in) : tp::layoutTidy(in);
}

LayoutInput randomTree(int n, unsigned seed) {
    return tp::testing::randomLayoutTree(n, seed);
}

// Nodes 0..n-1 in one line, each the only child of the previous one.
LayoutInput chain(int n) {
    LayoutInput in;
    in.nodes.resize(n);
    in.children.resize(n);
    for (int i = 0; i + 1 < n; ++i) in.children[i] = {i + 1};
    return in;
}

struct Rect {
    double left, top, right, bottom;
};

Rect rectOf(const LayoutInput& in, const LayoutResult& r, int i) {
    const LayoutPoint c = r.centers[i];
    const double w = in.nodes[i].width / 2, h = in.nodes[i].height / 2;
    return {c.x - w, c.y - h, c.x + w, c.y + h};
}

double distance(LayoutPoint a, LayoutPoint b) {
    return std::hypot(a.x - b.x, a.y - b.y);
}

// The first pair of overlapping boxes, as a message, or an empty string. Sorted by left edge, each box is
// compared only with those that start before it ends.
std::string findOverlap(const LayoutInput& in, const LayoutResult& r) {
    const int n = static_cast<int>(in.nodes.size());
    std::vector<int> order(n);
    for (int i = 0; i < n; ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return rectOf(in, r, a).left < rectOf(in, r, b).left; });
    constexpr double eps = 0.01;
    for (int a = 0; a < n; ++a) {
        const Rect ra = rectOf(in, r, order[a]);
        for (int b = a + 1; b < n; ++b) {
            const Rect rb = rectOf(in, r, order[b]);
            if (rb.left >= ra.right - eps) break;
            if (rb.top < ra.bottom - eps && ra.top < rb.bottom - eps)
                return "nodes " + std::to_string(order[a]) + " and " + std::to_string(order[b]) + " overlap";
        }
    }
    return {};
}

// Siblings left to right in input order, with at least nodeSep between them.
std::string findDisorder(const LayoutInput& in, const LayoutResult& r) {
    for (size_t p = 0; p < in.children.size(); ++p) {
        const std::vector<int>& c = in.children[p];
        for (size_t k = 1; k < c.size(); ++k) {
            const double gap = rectOf(in, r, c[k]).left - rectOf(in, r, c[k - 1]).right;
            if (r.centers[c[k]].x <= r.centers[c[k - 1]].x || gap < in.nodeSep - kTolerance)
                return "children " + std::to_string(c[k - 1]) + ", " + std::to_string(c[k]) + " of " +
                       std::to_string(p) + " are out of order or too close";
        }
    }
    return {};
}

// Every child's top is at least rankSep below its parent's bottom.
std::string findInversion(const LayoutInput& in, const LayoutResult& r) {
    for (size_t p = 0; p < in.children.size(); ++p)
        for (int c : in.children[p])
            if (rectOf(in, r, c).top - rectOf(in, r, p).bottom < in.rankSep - kTolerance)
                return "node " + std::to_string(c) + " is not below its parent " + std::to_string(p);
    return {};
}

// One edge per (parent, child) in input order, from the parent's bottom centre to the child's top centre,
// made of 3k+1 bezier points.
std::string findBadEdge(const LayoutInput& in, const LayoutResult& r) {
    size_t k = 0;
    for (size_t p = 0; p < in.children.size(); ++p) {
        for (int c : in.children[p]) {
            if (k >= r.edges.size()) return "too few edges";
            const std::vector<LayoutPoint>& e = r.edges[k++];
            const std::string name = "edge " + std::to_string(p) + "->" + std::to_string(c);
            if (e.size() < 4 || e.size() % 3 != 1) return name + " is not a bezier";
            const LayoutPoint from{r.centers[p].x, rectOf(in, r, p).bottom};
            const LayoutPoint to{r.centers[c].x, rectOf(in, r, c).top};
            if (distance(e.front(), from) > kTolerance)
                return name + " does not start at the parent's bottom";
            if (distance(e.back(), to) > kTolerance) return name + " does not end at the child's top";
        }
    }
    return k == r.edges.size() ? std::string() : "too many edges";
}

// All boxes inside [0,width]x[0,height], touching its left and top sides.
std::string findOutside(const LayoutInput& in, const LayoutResult& r) {
    if (in.nodes.empty()) return {};
    double left = 1e300, top = 1e300;
    for (int i = 0; i < static_cast<int>(in.nodes.size()); ++i) {
        const Rect b = rectOf(in, r, i);
        if (b.left < -kTolerance || b.top < -kTolerance || b.right > r.width + kTolerance ||
            b.bottom > r.height + kTolerance)
            return "node " + std::to_string(i) + " is outside the bounding box";
        left = std::min(left, b.left);
        top = std::min(top, b.top);
    }
    if (std::abs(left) > kTolerance || std::abs(top) > kTolerance)
        return "the bounding box does not start at 0,0";
    return {};
}

// All the rules at once; the message names the first one broken.
std::string checkLayout(const LayoutInput& in, const LayoutResult& r) {
    if (!r.ok) return "layout failed: " + r.error;
    if (r.centers.size() != in.nodes.size()) return "wrong number of centres";
    for (auto check : {findOverlap, findDisorder, findInversion, findBadEdge, findOutside})
        if (std::string error = check(in, r); !error.empty()) return error;
    return {};
}

// A wide node's children in reading order: row by row (top to bottom), left to right in a row, at most
// `perRow` to a row; `rows` gets the number of rows.
std::string findWrapDisorder(const LayoutInput& in, const LayoutResult& r, int parent, int perRow,
                             int& rows) {
    const std::vector<int>& c = in.children[parent];
    rows = c.empty() ? 0 : 1;
    int inRow = 1;
    for (size_t k = 1; k < c.size(); ++k) {
        const LayoutPoint a = r.centers[c[k - 1]], b = r.centers[c[k]];
        const double topA = rectOf(in, r, c[k - 1]).top, topB = rectOf(in, r, c[k]).top;
        if (std::abs(topA - topB) < kTolerance && b.x > a.x) {
            if (++inRow > perRow)
                return "row " + std::to_string(rows) + " has more than " + std::to_string(perRow);
        } else if (topB > topA && b.x < a.x) {
            ++rows, inRow = 1;
        } else {
            return "children " + std::to_string(c[k - 1]) + " and " + std::to_string(c[k]) +
                   " are not in reading order";
        }
    }
    return {};
}

// No edge from a wide node passes through a box other than its own two ends (the bus runs between rows).
// The straight edges of the other nodes may: neither dot nor tidy promise otherwise.
std::string findEdgeThroughBox(const LayoutInput& in, const LayoutResult& r, size_t wide = 30) {
    size_t k = 0;
    for (size_t p = 0; p < in.children.size(); ++p)
        for (int c : in.children[p]) {
            const std::vector<LayoutPoint>& e = r.edges[k++];
            if (in.children[p].size() <= wide) continue;
            for (size_t i = 0; i + 3 < e.size(); i += 3) {
                const LayoutPoint a = e[i], b = e[i + 3];
                for (int v = 0; v < static_cast<int>(in.nodes.size()); ++v) {
                    if (v == static_cast<int>(p) || v == c) continue;
                    const Rect box = rectOf(in, r, v);
                    const double l = std::min(a.x, b.x), rt = std::max(a.x, b.x);
                    const double t = std::min(a.y, b.y), bt = std::max(a.y, b.y);
                    if (rt > box.left + 0.5 && l < box.right - 0.5 && bt > box.top + 0.5 &&
                        t < box.bottom - 0.5)
                        return "edge " + std::to_string(p) + "->" + std::to_string(c) + " crosses node " +
                               std::to_string(v);
                }
            }
        }
    for (const std::vector<LayoutPoint>& bus : r.buses)
        for (int v = 0; v < static_cast<int>(in.nodes.size()); ++v) {
            const Rect box = rectOf(in, r, v);
            const double l = std::min(bus.front().x, bus.back().x),
                         rt = std::max(bus.front().x, bus.back().x);
            const double t = std::min(bus.front().y, bus.back().y),
                         bt = std::max(bus.front().y, bus.back().y);
            if (rt > box.left + 0.5 && l < box.right - 0.5 && bt > box.top + 0.5 && t < box.bottom - 0.5)
                return "a bus line crosses node " + std::to_string(v);
        }
    return {};
}

// The edges of a layoutWrapped result: as findBadEdge for a plain parent; a wrapped child's edge drops
// straight down from a horizontal bus line to the child's top, and some bus line starts at each wide parent's
// bottom centre.
std::string findBadWrappedEdge(const LayoutInput& in, const LayoutResult& r, size_t wide = 30) {
    auto onBus = [&](LayoutPoint p, bool horizontal) {
        for (const std::vector<LayoutPoint>& b : r.buses) {
            const LayoutPoint a = b.front(), z = b.back();
            if (horizontal && std::abs(a.y - z.y) < 1e-9 && std::abs(p.y - a.y) < kTolerance &&
                p.x >= std::min(a.x, z.x) - kTolerance && p.x <= std::max(a.x, z.x) + kTolerance)
                return true;
            if (!horizontal && distance(a, p) < kTolerance) return true;
        }
        return false;
    };
    size_t k = 0;
    for (size_t p = 0; p < in.children.size(); ++p) {
        const bool isWide = in.children[p].size() > wide;
        if (isWide && !onBus({r.centers[p].x, rectOf(in, r, p).bottom}, false))
            return "no trunk from wide node " + std::to_string(p);
        for (int c : in.children[p]) {
            if (k >= r.edges.size()) return "too few edges";
            const std::vector<LayoutPoint>& e = r.edges[k++];
            const std::string name = "edge " + std::to_string(p) + "->" + std::to_string(c);
            if (e.size() < 4 || e.size() % 3 != 1) return name + " is not a bezier";
            const LayoutPoint to{r.centers[c].x, rectOf(in, r, c).top};
            if (distance(e.back(), to) > kTolerance) return name + " does not end at the child's top";
            if (!isWide) {
                if (distance(e.front(), {r.centers[p].x, rectOf(in, r, p).bottom}) > kTolerance)
                    return name + " does not start at the parent's bottom";
            } else if (std::abs(e.front().x - to.x) > kTolerance || e.front().y >= to.y ||
                       !onBus(e.front(), true)) {
                return name + " does not drop from a bus line";
            }
        }
    }
    return k == r.edges.size() ? std::string() : "too many edges";
}

// Every box and every edge inside [0,width]x[0,height] (a bus lane may lie left of every box).
std::string findOutsideWithEdges(const LayoutInput& in, const LayoutResult& r) {
    auto outside = [&](double x, double y) {
        return x < -kTolerance || y < -kTolerance || x > r.width + kTolerance || y > r.height + kTolerance;
    };
    for (int i = 0; i < static_cast<int>(in.nodes.size()); ++i) {
        const Rect b = rectOf(in, r, i);
        if (outside(b.left, b.top) || outside(b.right, b.bottom))
            return "node " + std::to_string(i) + " is outside the bounding box";
    }
    for (const auto* lines : {&r.edges, &r.buses})
        for (const std::vector<LayoutPoint>& e : *lines)
            for (const LayoutPoint& p : e)
                if (outside(p.x, p.y)) return "an edge or a bus line leaves the bounding box";
    return {};
}

// The rules a wrapped layout keeps (order within a parent is checked by findWrapDisorder).
std::string checkWrapped(const LayoutInput& in, const LayoutResult& r) {
    if (!r.ok) return "layout failed: " + r.error;
    if (r.centers.size() != in.nodes.size()) return "wrong number of centres";
    for (auto check : {findOverlap, findInversion, findOutsideWithEdges})
        if (std::string error = check(in, r); !error.empty()) return error;
    return findBadWrappedEdge(in, r);
}

#define QVERIFY_LAYOUT(in, r)                                                                                \
    do {                                                                                                     \
        const std::string layoutError = checkLayout(in, r);                                                  \
        QVERIFY2(layoutError.empty(), layoutError.c_str());                                                  \
    } while (false)

} // namespace

class TestLayout : public QObject {
    Q_OBJECT

  private:
    static void addAlgorithms() {
        QTest::addColumn<bool>("dot");
        QTest::newRow("dot") << true;
        QTest::newRow("tidy") << false;
    }

  private slots:
    void smallTree_data() { addAlgorithms(); }
    void smallTree() {
        QFETCH(bool, dot);
        // 0 -> (1 -> (4, 5), 2, 3 -> 6), widths differ so that centring and separation are visible.
        LayoutInput in;
        in.nodes = {{100, 40}, {80, 30}, {150, 40}, {60, 50}, {120, 40}, {40, 40}, {90, 30}};
        in.children = {{1, 2, 3}, {4, 5}, {}, {6}, {}, {}, {}};
        const LayoutResult r = run(dot, in);
        QVERIFY_LAYOUT(in, r);
        QCOMPARE(r.edges.size(), size_t(6));
        QVERIFY(r.centers[1].x < r.centers[2].x && r.centers[2].x < r.centers[3].x);
        QVERIFY(r.centers[4].x < r.centers[5].x);
    }

    void randomTrees_data() { addAlgorithms(); }
    void randomTrees() {
        QFETCH(bool, dot);
        for (unsigned seed = 1; seed <= 20; ++seed) {
            const LayoutInput in = randomTree(static_cast<int>(10 + seed * 7), seed);
            const LayoutResult r = run(dot, in);
            QVERIFY_LAYOUT(in, r);
        }
    }

    void separations_data() { addAlgorithms(); }
    void separations() {
        QFETCH(bool, dot);
        // Wide gaps make a broken unit conversion (points vs inches) visible.
        LayoutInput in = randomTree(60, 7);
        in.rankSep = 90;
        in.nodeSep = 50;
        const LayoutResult r = run(dot, in);
        QVERIFY_LAYOUT(in, r);
        // The gaps are not much larger than asked for either: siblings of one leaf-only parent are packed.
        for (size_t p = 0; p < in.children.size(); ++p) {
            const std::vector<int>& c = in.children[p];
            if (c.size() < 2) continue;
            const double gap = rectOf(in, r, c[1]).left - rectOf(in, r, c[0]).right;
            const double rank = rectOf(in, r, c[0]).top - rectOf(in, r, static_cast<int>(p)).bottom;
            QVERIFY2(rank < in.rankSep + 60 + kTolerance, "levels too far apart");
            if (in.children[c[0]].empty() && in.children[c[1]].empty())
                QVERIFY2(gap < in.nodeSep + kTolerance, "leaf siblings too far apart");
        }
    }

    void singleNode_data() { addAlgorithms(); }
    void singleNode() {
        QFETCH(bool, dot);
        LayoutInput in;
        in.nodes = {{130, 44}};
        const LayoutResult r = run(dot, in);
        QVERIFY2(r.ok, r.error.c_str());
        QCOMPARE(r.centers.size(), size_t(1));
        QVERIFY(r.edges.empty());
        QVERIFY(std::abs(r.centers[0].x - 65) <= kTolerance && std::abs(r.centers[0].y - 22) <= kTolerance);
        QVERIFY(std::abs(r.width - 130) <= kTolerance && std::abs(r.height - 44) <= kTolerance);
    }

    void emptyInput_data() { addAlgorithms(); }
    void emptyInput() {
        QFETCH(bool, dot);
        const LayoutResult r = run(dot, LayoutInput{});
        QVERIFY2(r.ok, r.error.c_str());
        QVERIFY(r.centers.empty());
        QVERIFY(r.edges.empty());
        QCOMPARE(r.width, 0.0);
        QCOMPARE(r.height, 0.0);
    }

    void forest_data() { addAlgorithms(); }
    void forest() {
        QFETCH(bool, dot);
        // Roots 0, 3 and 5 (a deep tree, a single node, a bush), with child lists missing for the last
        // leaves.
        LayoutInput in;
        in.nodes = {{100, 40}, {80, 40}, {80, 40}, {60, 30}, {70, 40},
                    {120, 50}, {50, 40}, {50, 40}, {50, 40}};
        in.children = {{1}, {2}, {}, {}, {}, {6, 7, 8, 4}};
        const LayoutResult r = run(dot, in);
        QVERIFY_LAYOUT(in, r);
        QCOMPARE(r.edges.size(), size_t(6));
        // The roots share the top rank and keep their index order left to right.
        const std::vector<int> roots{0, 3, 5};
        for (int root : roots) {
            QVERIFY2(std::abs(r.centers[root].y - r.centers[0].y) <= kTolerance, "roots on different ranks");
            for (int i = 0; i < static_cast<int>(in.nodes.size()); ++i)
                if (std::find(roots.begin(), roots.end(), i) == roots.end())
                    QVERIFY2(r.centers[i].y > r.centers[root].y, "a non-root on the top rank");
        }
        QVERIFY(rectOf(in, r, 0).right < rectOf(in, r, 3).left);
        QVERIFY(rectOf(in, r, 3).right < rectOf(in, r, 5).left);
        // Each tree stays on its side of the next: the bush lies right of the deep tree.
        QVERIFY(rectOf(in, r, 2).right < rectOf(in, r, 6).left);
    }

    void rootsInIndexOrder_data() { addAlgorithms(); }
    void rootsInIndexOrder() {
        QFETCH(bool, dot);
        // Roots 2 and 4 come after the nodes below them: still, root 2's tree is on the left.
        LayoutInput in;
        in.nodes.resize(5);
        in.children = {{}, {}, {1}, {}, {0, 3}};
        const LayoutResult r = run(dot, in);
        QVERIFY_LAYOUT(in, r);
        QVERIFY(rectOf(in, r, 2).right < rectOf(in, r, 4).left);
        QVERIFY(rectOf(in, r, 1).right < rectOf(in, r, 0).left);
        QCOMPARE(r.centers[2].y, r.centers[4].y);
    }

    void manyRoots_data() { addAlgorithms(); }
    void manyRoots() {
        QFETCH(bool, dot);
        // Ten copies of a small tree, concatenated: ten roots.
        const LayoutInput one = randomTree(12, 3);
        LayoutInput in;
        for (int copy = 0; copy < 10; ++copy) {
            const int base = static_cast<int>(in.nodes.size());
            for (size_t i = 0; i < one.nodes.size(); ++i) {
                in.nodes.push_back(one.nodes[i]);
                in.children.push_back(one.children[i]);
                for (int& c : in.children.back()) c += base;
            }
        }
        const LayoutResult r = run(dot, in);
        QVERIFY_LAYOUT(in, r);
        for (int copy = 1; copy < 10; ++copy)
            QVERIFY2(r.centers[copy * 12].x > r.centers[(copy - 1) * 12].x, "roots out of order");
    }

    void invalidInput_data() {
        QTest::addColumn<bool>("dot");
        QTest::addColumn<int>("nodeCount");
        QTest::addColumn<std::vector<std::vector<int>>>("children");
        const std::vector<std::pair<const char*, std::vector<std::vector<int>>>> cases = {
            {"index out of range", {{1, 3}, {}, {}}},
            {"negative index", {{-1}, {}, {}}},
            {"own child", {{1}, {1}, {}}},
            {"two parents", {{1, 2}, {2}, {}}},
            {"cycle without root", {{1}, {2}, {0}}},
            {"cycle beside a root", {{}, {2}, {1}}},
            {"more lists than nodes", {{1}, {2}, {}, {}}},
        };
        for (bool dot : {true, false})
            for (const auto& [name, children] : cases)
                QTest::newRow((std::string(dot ? "dot: " : "tidy: ") + name).c_str()) << dot << 3 << children;
    }
    void invalidInput() {
        QFETCH(bool, dot);
        QFETCH(int, nodeCount);
        QFETCH(std::vector<std::vector<int>>, children);
        LayoutInput in;
        in.nodes.resize(nodeCount);
        in.children = children;
        const LayoutResult r = run(dot, in);
        QVERIFY(!r.ok);
        QVERIFY(!r.error.empty());
        QVERIFY(!tp::layoutTree(in).ok);
    }

    void invalidSizes_data() { addAlgorithms(); }
    void invalidSizes() {
        QFETCH(bool, dot);
        LayoutInput in = chain(3);
        in.nodes[1].width = -5;
        QVERIFY(!run(dot, in).ok);
        in.nodes[1].width = std::nan("");
        QVERIFY(!run(dot, in).ok);
        in = chain(3);
        in.rankSep = -1;
        QVERIFY(!run(dot, in).ok);
    }

    void tidyCentresParents() {
        const LayoutInput in = randomTree(300, 11);
        const LayoutResult r = tp::layoutTidy(in);
        QVERIFY_LAYOUT(in, r);
        for (size_t p = 0; p < in.children.size(); ++p) {
            const std::vector<int>& c = in.children[p];
            if (c.empty()) continue;
            const double mid = (r.centers[c.front()].x + r.centers[c.back()].x) / 2;
            QVERIFY2(std::abs(r.centers[p].x - mid) < 1e-6, "parent not centred over its children");
        }
    }

    void tidyLevelsShareACentreLine() {
        LayoutInput in = chain(4);
        in.nodes = {{100, 40}, {100, 40}, {100, 40}, {100, 40}, {50, 80}};
        in.children = {{1, 4}, {2}, {3}, {}, {}};
        in.rankSep = 30;
        const LayoutResult r = tp::layoutTidy(in);
        QVERIFY_LAYOUT(in, r);
        // Level 1 holds nodes 1 (height 40) and 4 (height 80): its band is 80 high, starting at 40 + 30.
        QCOMPARE(r.centers[0].y, 20.0);
        QCOMPARE(r.centers[1].y, 110.0);
        QCOMPARE(r.centers[4].y, 110.0);
        QCOMPARE(r.centers[2].y, 150.0 + 30 + 20);
        QCOMPARE(r.height, 150.0 + 30 + 40 + 30 + 40);
    }

    // Small subtrees between two big ones are spread evenly rather than pushed to one side (Walker's shifts).
    void tidySpreadsSmallSubtrees() {
        LayoutInput in;
        // 0 -> (1, 2, 3, 4); 1 and 4 have five children each, 2 and 3 are leaves.
        in.nodes.resize(15);
        in.children.resize(15);
        in.children[0] = {1, 2, 3, 4};
        in.children[1] = {5, 6, 7, 8, 9};
        in.children[4] = {10, 11, 12, 13, 14};
        const LayoutResult r = tp::layoutTidy(in);
        QVERIFY_LAYOUT(in, r);
        const double g1 = r.centers[2].x - r.centers[1].x, g2 = r.centers[3].x - r.centers[2].x,
                     g3 = r.centers[4].x - r.centers[3].x;
        QVERIFY2(std::abs(g1 - g2) < 1e-6 && std::abs(g2 - g3) < 1e-6, "middle subtrees not spread evenly");
    }

    void bigRandomTree_data() { addAlgorithms(); }
    void bigRandomTree() {
        QFETCH(bool, dot);
        const LayoutInput in = randomTree(2000, 42);
        const LayoutResult r = run(dot, in);
        QVERIFY_LAYOUT(in, r);
        QCOMPARE(r.edges.size(), size_t(1999));
    }

    void deepChainTidy() {
        LayoutInput in = chain(20000);
        in.nodes[500].width = 300; // the widest box sets the width
        const LayoutResult r = tp::layoutTidy(in);
        QVERIFY_LAYOUT(in, r);
        QCOMPARE(r.width, 300.0);
        for (int i = 1; i < 20000; ++i) QCOMPARE(r.centers[i].x, r.centers[0].x);
        QCOMPARE(r.height, 20000 * 40.0 + 19999 * 40.0);
    }

    void deepForestTidy() {
        // Two deep chains side by side, each a root: their contours are compared all the way down.
        LayoutInput in = chain(20000);
        in.children[9999].clear();
        const LayoutResult r = tp::layoutTidy(in);
        QVERIFY_LAYOUT(in, r);
        QVERIFY(r.centers[10000].x > r.centers[9999].x);
        QCOMPARE(r.centers[10000].y, r.centers[0].y);
    }

    void layoutTreeChooses() {
        const LayoutInput in = randomTree(40, 5);
        const LayoutResult tidy = tp::layoutTidy(in), dot = tp::layoutWithDot(in);
        QVERIFY(tidy.ok && dot.ok);
        auto same = [](const LayoutResult& a, const LayoutResult& b) {
            for (size_t i = 0; i < a.centers.size(); ++i)
                if (a.centers[i].x != b.centers[i].x || a.centers[i].y != b.centers[i].y) return false;
            return a.width == b.width && a.height == b.height;
        };
        QVERIFY2(!same(tidy, dot),
                 "the two algorithms gave the same layout: this test cannot tell them apart");
        QVERIFY(same(tp::layoutTree(in, 40), dot));
        QVERIFY(same(tp::layoutTree(in, 39), tidy));
        QVERIFY(same(tp::layoutTree(in, 0), tidy));
    }

    // The lock serialises Graphviz: concurrent callers get the same layout as a lone one.
    void dotFromThreads() {
        const LayoutInput in = randomTree(150, 9);
        const LayoutResult expected = tp::layoutWithDot(in);
        QVERIFY(expected.ok);
        std::vector<LayoutResult> results(4);
        std::vector<std::thread> threads;
        for (auto& result : results) threads.emplace_back([&in, &result] { result = tp::layoutWithDot(in); });
        for (auto& t : threads) t.join();
        for (const auto& result : results) {
            QVERIFY2(result.ok, result.error.c_str());
            QCOMPARE(result.width, expected.width);
            QCOMPARE(result.centers[149].x, expected.centers[149].x);
        }
    }
    // 2,000 hidden latches under one parallel: 67 balanced rows of at most 30, none over another, the bus
    // clear of every box; the block is about as high as it is wide instead of a 2,000-box strip.
    void wideNodeWraps() {
        LayoutInput in;
        const int k = 2000;
        in.nodes.assign(k + 1, {110, 36});
        in.children.resize(k + 1);
        for (int i = 1; i <= k; ++i) in.children[0].push_back(i);
        const LayoutResult r = tp::layoutWrapped(in, {});
        const std::string error = checkWrapped(in, r);
        QVERIFY2(error.empty(), error.c_str());
        int rows = 0;
        const std::string order = findWrapDisorder(in, r, 0, 30, rows);
        QVERIFY2(order.empty(), order.c_str());
        QCOMPARE(rows, 67);
        QVERIFY2(r.width < 30 * 130 && r.height < r.width * 2, qPrintable(QString::number(r.width)));
        const std::string through = findEdgeThroughBox(in, r);
        QVERIFY2(through.empty(), through.c_str());
        // The strip, for comparison: 2,000 boxes side by side.
        QVERIFY(tp::layoutWrapped(in, {tp::WideNodes::Mode::Strip}).width > k * 110);
    }

    // Wide nodes below wide nodes, with subtrees of their own, in a tree laid out by dot and by tidy: no two
    // boxes overlap and nothing else is drawn over a block.
    void nestedWideNodes_data() {
        QTest::addColumn<int>("dotLimit");
        QTest::newRow("dot") << 100000;
        QTest::newRow("tidy") << 0;
    }
    void nestedWideNodes() {
        QFETCH(int, dotLimit);
        LayoutInput in = randomTree(300, 11);
        auto addKids = [&](int parent, int count, double w) {
            for (int i = 0; i < count; ++i) {
                in.nodes.push_back({w + (i % 5) * 13, 30.0 + (i % 3) * 10});
                in.children.emplace_back();
                in.children[parent].push_back(static_cast<int>(in.nodes.size()) - 1);
            }
        };
        addKids(0, 45, 60); // the root, wide
        addKids(7, 40, 80); // a node in the middle, wide
        const int inner = in.children[0].back();
        addKids(inner, 35, 50);                                        // a wide child of the root's block
        for (int i = 0; i < 6; ++i) addKids(in.children[7][i], 3, 70); // subtrees inside a block
        const LayoutResult r = tp::layoutWrapped(in, {tp::WideNodes::Mode::Rows, 30}, dotLimit);
        const std::string error = checkWrapped(in, r);
        QVERIFY2(error.empty(), error.c_str());
        int rows = 0;
        for (int parent : {0, 7, inner}) {
            const std::string order = findWrapDisorder(in, r, parent, 30, rows);
            QVERIFY2(order.empty(), order.c_str());
            QVERIFY(rows >= 2);
        }
        const std::string through = findEdgeThroughBox(in, r);
        QVERIFY2(through.empty(), through.c_str());
    }

    // One column: every child of the wide node in its own row, left-aligned, top to bottom.
    void wideNodeAsColumn() {
        LayoutInput in;
        in.nodes.assign(41, {90, 30});
        in.children.resize(41);
        for (int i = 1; i <= 40; ++i) in.children[0].push_back(i);
        const LayoutResult r = tp::layoutWrapped(in, {tp::WideNodes::Mode::Column, 30});
        const std::string error = checkWrapped(in, r);
        QVERIFY2(error.empty(), error.c_str());
        for (int i = 2; i <= 40; ++i) {
            QCOMPARE(r.centers[i].x, r.centers[1].x);
            QVERIFY(r.centers[i].y > r.centers[i - 1].y);
        }
        const std::string through = findEdgeThroughBox(in, r);
        QVERIFY2(through.empty(), through.c_str());
    }

    // No wide node, or the Strip mode: exactly layoutTree's result.
    void narrowTreesUnchanged() {
        const LayoutInput in = randomTree(200, 3);
        const LayoutResult a = tp::layoutTree(in), b = tp::layoutWrapped(in, {});
        QVERIFY(a.ok && b.ok);
        QVERIFY(a.centers == b.centers);
        QVERIFY(a.edges == b.edges);
        LayoutInput bad = in;
        bad.children[5].push_back(0);                              // a cycle through the root
        for (int i = 0; i < 40; ++i) bad.children[1].push_back(2); // wide, and 2 has parents twice over
        QVERIFY(!tp::layoutWrapped(bad, {}).ok);
    }
};

QTEST_APPLESS_MAIN(TestLayout)
#include "test_layout.moc"
