cmake_minimum_required(VERSION 3.21)
project(Treeplate VERSION 0.1.0 LANGUAGES CXX C)
# The date of this version, for the AppStream release entry (resources/packaging/): change it with the version.
set(TREEPLATE_RELEASE_DATE 2026-12-21)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
# Warnings are bugs.
add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12 reports -Wrestrict inside libstdc++ for `"literal" + std::string&&` at -O2 (GCC bug 105651, a false
# positive fixed in GCC 13); silence that one diagnostic rather than contort string code around it.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
include(tests/sanitizers.cmake)

find_package(PkgConfig REQUIRED)
find_package(yaml-cpp REQUIRED)
pkg_check_modules(GV REQUIRED IMPORTED_TARGET libgvc libcgraph)
find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets Svg Test)

set(CMAKE_AUTOMOC ON)
enable_testing()

# Where the bundled examples and the built-in template library live, for tools and tests.
set(TREEPLATE_RESOURCES_DIR "${CMAKE_CURRENT_SOURCE_DIR}/resources")

add_subdirectory(core)
add_subdirectory(ui)
add_subdirectory(app)
add_subdirectory(tests)
add_subdirectory(resources/packaging)
