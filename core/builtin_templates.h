// The built-in template library (resources/templates/*.yaml), compiled into the binary.
#pragma once

#include <string>
#include <vector>

namespace tp {

struct BuiltinFile {
    const char* name; // e.g. "latch.yaml"
    const char* text;
};

const std::vector<BuiltinFile>& builtinTemplateFiles();

} // namespace tp
