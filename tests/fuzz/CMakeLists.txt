# libFuzzer targets (TREEPLATE_FUZZ=ON, clang). The core is built with libFuzzer's coverage and ASan+UBSan
# (tests/sanitizers.cmake); these link libFuzzer's main. `cmake --build B --target fuzzers` builds them,
# run_fuzzers.sh runs them with seed corpora and dictionaries.
set(FUZZ_TARGETS fuzz_pipeline fuzz_expression fuzz_template_args fuzz_samples)
foreach(name ${FUZZ_TARGETS})
  add_executable(${name} ${name}.cpp fuzz_util.h)
  set_target_properties(${name} PROPERTIES AUTOMOC OFF)
  target_link_libraries(${name} PRIVATE treeplate_core)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
add_custom_target(fuzzers DEPENDS ${FUZZ_TARGETS})
