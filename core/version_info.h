// Which Treeplate this is and which libraries it runs on, for `--version` and Help ▸ About.
#pragma once

#include <string>

namespace tp {

// The project's version (CMake's `project(Treeplate VERSION ...)`), e.g. "0.1.0".
const char* treeplateVersion();

// The engine's libraries, "yaml-cpp 0.7.0, Graphviz 2.43.0, Duktape 2.7.0" (the GUI adds Qt's).
std::string engineLibraryVersions();

} // namespace tp
