// What one input may cost at most. A hostile or broken file (an alias bomb, a template that grows its
// arguments, a device instead of a file) ends with a located error that names the limit it hit, instead of
// running until time or memory is gone. The limits are process-wide: set them once at start (the CLI's
// --max-* options) before anything is read.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace tp {

struct InputLimits {
    std::uint64_t maxFileBytes = 256ull << 20;      // a document, import or samples file
    std::size_t maxAliasNodes = 1'000'000;          // values that aliases copy in, per file
    std::size_t maxNodes = 1'000'000;               // nodes of an expanded tree
    std::uint64_t maxExpansionBytes = 128ull << 20; // text that template substitution produces
};

InputLimits& inputLimits();

// The error at the alias that passes maxAliasNodes (the rest of the file's aliases read as null).
std::string aliasLimitMessage();

// "256 MB", "1.5 GB", "900 bytes": a size as a message says it.
std::string describeBytes(std::uint64_t bytes);

// Reads "1000000", "256M", "2G", "512K" (binary units); false for anything else or 0.
bool parseSize(const std::string& text, std::uint64_t& out);

} // namespace tp
