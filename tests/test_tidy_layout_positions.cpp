// The tidy layout's positions, bit for bit, on 300 random trees and forests (1 to 3,000 nodes, 1 to 7
// children, zero widths included), against a hash of what the layout computed before its walks ran on a
// preorder renumbering (issue 13): the renumbering changed where values are stored, not one of them.
#include "layout.h"

#include <QtTest>

#include <cstdint>
#include <cstring>
#include <random>

namespace {

tp::LayoutInput randomTree(int n, unsigned seed, int maxKids) {
    std::mt19937 rng(seed);
    tp::LayoutInput in;
    in.nodes.resize(n);
    in.children.resize(n);
    for (auto& node : in.nodes) {
        node.width = std::uniform_int_distribution<int>(0, 200)(rng);
        node.height = std::uniform_int_distribution<int>(24, 60)(rng);
    }
    std::vector<int> frontier{0};
    int next = 1;
    while (next < n) {
        const size_t pick = std::uniform_int_distribution<size_t>(0, frontier.size() - 1)(rng);
        const int v = frontier[pick];
        frontier[pick] = frontier.back();
        frontier.pop_back();
        const int k = std::uniform_int_distribution<int>(1, maxKids)(rng);
        for (int i = 0; i < k && next < n; ++i) {
            in.children[v].push_back(next);
            frontier.push_back(next++);
        }
    }
    return in;
}

} // namespace

class TestTidyLayoutPositions : public QObject {
    Q_OBJECT
  private slots:
    void sameAsBeforeTheRenumbering();
};

void TestTidyLayoutPositions::sameAsBeforeTheRenumbering() {
    std::uint64_t h = 1469598103934665603ull; // FNV-1a over the doubles' bits
    auto mix = [&](double d) {
        std::uint64_t b;
        std::memcpy(&b, &d, 8);
        h = (h ^ b) * 1099511628211ull;
    };
    for (unsigned seed = 1; seed <= 300; ++seed) {
        tp::LayoutInput in =
            randomTree(1 + static_cast<int>(seed * 37 % 3000), seed, 1 + static_cast<int>(seed % 7));
        if (seed % 3 == 0) // a forest: the last child of every node of 3 or more children becomes a root
            for (auto& c : in.children)
                if (c.size() > 2) c.pop_back();
        const tp::LayoutResult r = tp::layoutTidy(in);
        QVERIFY(r.ok);
        mix(r.ok);
        mix(r.width);
        mix(r.height);
        for (const auto& p : r.centers) {
            mix(p.x);
            mix(p.y);
        }
        for (const auto& e : r.edges)
            for (const auto& p : e) {
                mix(p.x);
                mix(p.y);
            }
    }
    QCOMPARE(h, std::uint64_t(0x28944777100c1de7ull));
}

QTEST_APPLESS_MAIN(TestTidyLayoutPositions)
#include "test_tidy_layout_positions.moc"
