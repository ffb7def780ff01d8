// The tidy layout's positions, bit for bit, on 300 random trees and forests (1 to 3,000 nodes, 1 to 7
// children, zero widths included), against a hash of what the layout computed before its walks ran on a
// preorder renumbering (issue 13): the renumbering changed where values are stored, not one of them.
#include "layout.h"
#include "layout_test_trees.h"

#include <QtTest>

#include <cstdint>
#include <cstring>

namespace {

// Widths from 0 (a box narrower than its neighbours' gaps) and up to `maxKids` children.
tp::LayoutInput randomTree(int n, unsigned seed, int maxKids) {
    return tp::testing::randomLayoutTree(n, seed, maxKids, /*minWidth=*/0);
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
