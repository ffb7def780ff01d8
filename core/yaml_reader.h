// Reads YAML text into a located Value tree (yaml-cpp underneath). Syntax errors and duplicate keys
// (which yaml-cpp accepts silently) become diagnostics with file, line and column.
#pragma once

#include "diagnostics.h"
#include "value.h"

#include <optional>
#include <string>

namespace tp {

// Parses one YAML document. Returns nothing on a syntax error (reported in `diags`).
std::optional<Value> readYaml(const std::string& text, const std::string& fileName, Diagnostics& diags);

// Reads a whole file; a missing or unreadable file is an error in `diags`.
std::optional<std::string> readTextFile(const std::string& path, Diagnostics& diags);

} // namespace tp
