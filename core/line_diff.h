// Which lines differ between two texts: the text pane applies a change as the few replacements it takes,
// so that the unchanged lines keep their layout and highlighting (a structured edit of a large file touches
// a handful of lines, often far apart).
#pragma once

#include <functional>
#include <optional>
#include <vector>

namespace tp {

// Lines [aBegin, aEnd) of the old text are replaced by lines [bBegin, bEnd) of the new one.
struct LineHunk {
    int aBegin = 0, aEnd = 0, bBegin = 0, bEnd = 0;
    bool operator==(const LineHunk&) const = default;
};

// The shortest set of replacements turning `oldCount` lines into `newCount` lines, in order (Myers' O(ND)
// difference); `same(i, j)` compares old line i with new line j. std::nullopt when more than `maxEdits`
// lines would be inserted or deleted: the caller replaces the whole differing middle instead.
std::optional<std::vector<LineHunk>> diffLines(int oldCount, int newCount,
                                               const std::function<bool(int, int)>& same, int maxEdits);

} // namespace tp
