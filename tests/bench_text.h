// Text helpers shared by the Google Benchmark programs (labels and generated YAML).
#pragma once

#include <string>

namespace tp::benchtext {

// Concatenation by appending (GCC 12's -Wrestrict misfires on `"literal" + std::string` at -O2 and above).
template <class... Parts> std::string cat(const Parts&... parts) {
    std::string s;
    (s.append(parts), ...);
    return s;
}

// 12345 -> "12,345", for labels.
inline std::string thousands(long long n) {
    const std::string digits = std::to_string(n);
    std::string s;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) s += ',';
        s += digits[i];
    }
    return s;
}

} // namespace tp::benchtext
