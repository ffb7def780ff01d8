#include "input_limits.h"

#include <cstdio>

namespace tp {

InputLimits& inputLimits() {
    static InputLimits limits;
    return limits;
}

std::string aliasLimitMessage() {
    return "aliases in this file copy in more than " + std::to_string(inputLimits().maxAliasNodes) +
           " values (an alias bomb?); the rest are read as null (raise the limit with --max-alias-nodes)";
}

std::string describeBytes(std::uint64_t bytes) {
    static constexpr const char* kUnits[] = {"KB", "MB", "GB", "TB"};
    if (bytes < 1024) return std::to_string(bytes) + (bytes == 1 ? " byte" : " bytes");
    double v = static_cast<double>(bytes) / 1024;
    int unit = 0;
    while (v >= 1024 && unit < 3) {
        v /= 1024;
        ++unit;
    }
    char buf[32];
    std::snprintf(buf, sizeof buf,
                  v < 10 && v != static_cast<double>(static_cast<long>(v)) ? "%.1f %s" : "%.0f %s", v,
                  kUnits[unit]);
    return buf;
}

bool parseSize(const std::string& text, std::uint64_t& out) {
    if (text.empty()) return false;
    std::uint64_t v = 0;
    std::size_t i = 0;
    for (; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i) {
        if (v > (UINT64_MAX - 9) / 10) return false;
        v = v * 10 + static_cast<std::uint64_t>(text[i] - '0');
    }
    if (i == 0) return false;
    int shift = 0;
    if (i < text.size()) {
        if (i + 1 != text.size()) return false;
        switch (text[i]) {
        case 'K':
        case 'k':
            shift = 10;
            break;
        case 'M':
        case 'm':
            shift = 20;
            break;
        case 'G':
        case 'g':
            shift = 30;
            break;
        case 'T':
        case 't':
            shift = 40;
            break;
        default:
            return false;
        }
    }
    if (v == 0 || v > (UINT64_MAX >> shift)) return false;
    out = v << shift;
    return true;
}

} // namespace tp
