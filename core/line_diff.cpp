#include "line_diff.h"

#include <algorithm>

namespace tp {

std::optional<std::vector<LineHunk>> diffLines(int n, int m, const std::function<bool(int, int)>& same,
                                               int maxEdits) {
    // The common ends cost nothing to skip and keep the search below small.
    int head = 0;
    while (head < n && head < m && same(head, head)) ++head;
    int tail = 0;
    while (tail < n - head && tail < m - head && same(n - 1 - tail, m - 1 - tail)) ++tail;
    const int an = n - head - tail, bm = m - head - tail;
    auto eq = [&](int x, int y) { return same(head + x, head + y); };

    // v[k + off]: the furthest old line reached on diagonal k (x - y = k) with d edits. trace[d] keeps the
    // diagonals -(d + 1) .. d + 1 of v as it was before step d (all that step d reads), to walk the path
    // back: O(D^2) memory, not O(D * (n + m)).
    const int limit = std::min(an + bm, maxEdits);
    const int off = limit + 1;
    std::vector<int> v(2 * limit + 3, 0);
    std::vector<std::vector<int>> trace;
    int found = -1;
    for (int d = 0; d <= limit && found < 0; ++d) {
        trace.emplace_back(v.begin() + (off - d - 1), v.begin() + (off + d + 2));
        for (int k = -d; k <= d; k += 2) {
            int x = (k == -d || (k != d && v[off + k - 1] < v[off + k + 1])) ? v[off + k + 1]
                                                                             : v[off + k - 1] + 1;
            int y = x - k;
            while (x < an && y < bm && eq(x, y)) ++x, ++y;
            v[off + k] = x;
            if (x >= an && y >= bm) {
                found = d;
                break;
            }
        }
    }
    if (found < 0) return std::nullopt;

    // Back from the end: each step of d is one deletion (x moved) or insertion (y moved).
    struct Step {
        int x, y;
        bool deletion;
    };
    std::vector<Step> steps;
    int x = an, y = bm;
    for (int d = found; d > 0; --d) {
        const std::vector<int>& w = trace[static_cast<std::size_t>(d)];
        auto pv = [&](int diagonal) { return w[static_cast<std::size_t>(diagonal + d + 1)]; };
        const int k = x - y;
        const int prevK = (k == -d || (k != d && pv(k - 1) < pv(k + 1))) ? k + 1 : k - 1;
        const int prevX = pv(prevK), prevY = prevX - prevK;
        while (x > prevX && y > prevY) --x, --y;
        steps.push_back({prevX, prevY, x != prevX});
        x = prevX;
        y = prevY;
    }
    std::reverse(steps.begin(), steps.end());

    std::vector<LineHunk> hunks;
    for (const Step& s : steps) {
        const int ax = head + s.x, by = head + s.y;
        if (hunks.empty() || hunks.back().aEnd != ax || hunks.back().bEnd != by)
            hunks.push_back({ax, ax, by, by});
        if (s.deletion)
            ++hunks.back().aEnd;
        else
            ++hunks.back().bEnd;
    }
    return hunks;
}

} // namespace tp
