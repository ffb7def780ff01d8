// Where something was written: file, 1-based line and column (0 = unknown).
#pragma once

#include <string>
#include <string_view>

namespace tp {

struct SourceLoc {
    const std::string* file = nullptr; // interned path, see internPath()
    int line = 0;
    int column = 0;

    std::string fileName() const { return file ? *file : std::string(); }
    bool known() const { return line > 0; }
    // The same place, `offset` characters further along the line (for columns inside an expression).
    SourceLoc shifted(int offset) const {
        SourceLoc l = *this;
        if (l.column > 0) l.column += offset;
        return l;
    }
};

// Paths are interned once so that every located value carries only a pointer.
const std::string* internPath(std::string_view path);

} // namespace tp
