# Every tests/test_*.cpp is a Qt Test suite run by ctest under the offscreen platform.
file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
# What `ctest -L core` and `ctest -L gui` run, to build without the app and the benchmarks (.ci/run's
# sanitizer stage).
add_custom_target(core_tests DEPENDS treeplate-cli)
add_custom_target(gui_tests DEPENDS treeplate-cli)
foreach(src ${TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE treeplate_ui Qt6::Test)
  target_compile_definitions(${name} PRIVATE
    TREEPLATE_RESOURCES="${TREEPLATE_RESOURCES_DIR}"
    TREEPLATE_CLI="$<TARGET_FILE:treeplate-cli>")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 600)
  # `ctest -L core` runs the engine and CLI suites, `-L gui` the widget ones (.ci/run's sanitizer stage).
  if(name MATCHES "^test_gui_")
    set_tests_properties(${name} PROPERTIES LABELS gui)
    add_dependencies(gui_tests ${name})
  else()
    set_tests_properties(${name} PROPERTIES LABELS core)
    add_dependencies(core_tests ${name})
  endif()
  # Instrumented builds: the sanitizers' options (tests/sanitizers.cmake), also for the CLI a test starts.
  if(TREEPLATE_SANITIZER_ENV)
    set_property(TEST ${name} APPEND PROPERTY ENVIRONMENT ${TREEPLATE_SANITIZER_ENV})
  endif()
endforeach()
target_compile_definitions(test_gui_about PRIVATE TREEPLATE_PROJECT_VERSION="${PROJECT_VERSION}")
target_compile_definitions(test_abtm2_load PRIVATE TREEPLATE_SHARED_EXAMPLES="${CMAKE_SOURCE_DIR}/../shared/examples")
target_compile_definitions(test_patch_corpus PRIVATE
  TREEPLATE_SHARED_EXAMPLES="${CMAKE_SOURCE_DIR}/../shared/examples"
  TREEPLATE_PATCH_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data/patch")

# GUI benchmarks (QBENCHMARK on the real widgets, offscreen): built, never run by ctest.
file(GLOB GUI_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/guibench_*.cpp)
foreach(src ${GUI_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE treeplate_ui Qt6::Test)
  target_compile_definitions(${name} PRIVATE TREEPLATE_RESOURCES="${TREEPLATE_RESOURCES_DIR}")
endforeach()

# Benchmarks (Google Benchmark): built, never run by ctest. tests/run_benchmarks.sh prints the table.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
  foreach(src ${BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE treeplate_core benchmark::benchmark)
    target_compile_definitions(${name} PRIVATE TREEPLATE_RESOURCES="${TREEPLATE_RESOURCES_DIR}")
  endforeach()
endif()

# libFuzzer targets (TREEPLATE_FUZZ=ON, clang): the `fuzzers` target builds them, tests/fuzz/run_fuzzers.sh
# runs them.
if(TREEPLATE_FUZZ)
  add_subdirectory(fuzz)
endif()

# The install tree and the .deb (resources/packaging/): shell scripts over the built programs, so they need the app
# built (not part of the sanitizer stage's core and gui labels).
add_test(NAME test_install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${CMAKE_BINARY_DIR}
                                   ${CMAKE_SOURCE_DIR} ${PROJECT_VERSION})
add_test(NAME test_deb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_deb.sh ${CMAKE_BINARY_DIR} ${PROJECT_VERSION})
set_tests_properties(test_install test_deb PROPERTIES LABELS package TIMEOUT 300)
# The benchmark inputs' generators (tests/gen_*.py) against the CLI.
add_test(NAME test_generators COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_generators.sh ${CMAKE_BINARY_DIR}
                                      ${CMAKE_SOURCE_DIR})
set_tests_properties(test_generators PROPERTIES LABELS package TIMEOUT 120)
