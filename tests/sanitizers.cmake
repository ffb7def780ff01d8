# Instrumented builds: TREEPLATE_SANITIZE (ASan + UBSan, any compiler) and TREEPLATE_FUZZ (the same plus
# libFuzzer's coverage, clang only; tests/fuzz). Flags apply to every target of the project, Duktape
# included; the system's libraries (Qt, yaml-cpp, Graphviz) stay uninstrumented.
option(TREEPLATE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TREEPLATE_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; implies the sanitizers)" OFF)

# A UB report stops the program (as an ASan one does), so a test or a fuzzer cannot run past it.
set(TREEPLATE_SANITIZER_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)

if(TREEPLATE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT CMAKE_C_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TREEPLATE_FUZZ needs clang (libFuzzer): configure with "
                        "-DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14")
  endif()
  # Coverage for libFuzzer in every object; only the fuzz targets link libFuzzer's main (tests/fuzz).
  add_compile_options(-fsanitize=fuzzer-no-link ${TREEPLATE_SANITIZER_FLAGS})
  add_link_options(-fsanitize=address,undefined)
elseif(TREEPLATE_SANITIZE)
  add_compile_options(${TREEPLATE_SANITIZER_FLAGS})
  add_link_options(-fsanitize=address,undefined)
endif()

# Set for every ctest test of an instrumented build (tests/CMakeLists.txt): stack traces for UBSan's
# reports. Nothing is suppressed (README, "Sanitizers and fuzzing"); LeakSanitizer runs with its defaults.
if(TREEPLATE_SANITIZE OR TREEPLATE_FUZZ)
  set(TREEPLATE_SANITIZER_ENV "UBSAN_OPTIONS=print_stacktrace=1")
endif()
