#include "version_info.h"

#include "treeplate_version.h"

#include <duktape.h>

namespace tp {

const char* treeplateVersion() {
    return TREEPLATE_VERSION;
}

std::string engineLibraryVersions() {
    // DUK_VERSION is major * 10000 + minor * 100 + patch.
    const long duk = DUK_VERSION;
    const std::string duktape =
        std::to_string(duk / 10000) + "." + std::to_string(duk / 100 % 100) + "." + std::to_string(duk % 100);
    return std::string("yaml-cpp ") + TREEPLATE_YAML_CPP_VERSION + ", Graphviz " +
           TREEPLATE_GRAPHVIZ_VERSION + ", Duktape " + duktape;
}

} // namespace tp
