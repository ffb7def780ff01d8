# Duktape 2.7, the JavaScript engine ABTM-2 embeds, from Debian's duktape-dev. Debian's shared libduktape is
# built without DUK_USE_EXEC_TIMEOUT_CHECK, so it cannot stop an endless loop in an action; the package also
# ships the amalgamated source, which is compiled here with that hook (and the interrupt counter it needs)
# switched on in a configured copy of its duk_config.h. Nothing of Duktape is kept in this repository.
find_path(DUKTAPE_SOURCE_DIR duktape.c PATHS /usr/share/duktape NO_DEFAULT_PATH)
if(NOT DUKTAPE_SOURCE_DIR)
  message(FATAL_ERROR "Duktape's source (/usr/share/duktape/duktape.c) not found: apt-get install duktape-dev")
endif()

set(DUK_OUT ${CMAKE_CURRENT_BINARY_DIR}/src)
file(READ ${DUKTAPE_SOURCE_DIR}/duk_config.h DUK_CONFIG)
string(REPLACE "#undef DUK_USE_INTERRUPT_COUNTER" "#define DUK_USE_INTERRUPT_COUNTER" DUK_CONFIG "${DUK_CONFIG}")
# Integers as integers inside the engine (invisible to scripts): counters and indices are cheaper.
string(REPLACE "#undef DUK_USE_FASTINT" "#define DUK_USE_FASTINT" DUK_CONFIG "${DUK_CONFIG}")
string(REPLACE "#undef DUK_USE_EXEC_TIMEOUT_CHECK"
  "#if defined(__cplusplus)\nextern \"C\"\n#endif\nint treeplate_duk_exec_timeout(void *udata);\n#define DUK_USE_EXEC_TIMEOUT_CHECK(udata) treeplate_duk_exec_timeout((udata))"
  DUK_CONFIG "${DUK_CONFIG}")
if(NOT DUK_CONFIG MATCHES "define DUK_USE_EXEC_TIMEOUT_CHECK")
  message(FATAL_ERROR "could not switch on DUK_USE_EXEC_TIMEOUT_CHECK in ${DUKTAPE_SOURCE_DIR}/duk_config.h")
endif()
file(WRITE ${DUK_OUT}/duk_config.h.new "${DUK_CONFIG}")
configure_file(${DUK_OUT}/duk_config.h.new ${DUK_OUT}/duk_config.h COPYONLY)
# duktape.h includes "duk_config.h" from its own folder: both are taken beside the configured copy.
configure_file(${DUKTAPE_SOURCE_DIR}/duktape.h ${DUK_OUT}/duktape.h COPYONLY)
# The regular-expression engine does not check the timeout: it stops only after its own step limit, 1e9
# steps (seconds of backtracking on `/(a+)+b/`). 1e7 steps stop such a pattern in about 0.1 s and leave
# ordinary patterns far below the limit.
file(READ ${DUKTAPE_SOURCE_DIR}/duktape.c DUK_SOURCE)
string(REPLACE "#define DUK_RE_EXECUTE_STEPS_LIMIT 1000000000L" "#define DUK_RE_EXECUTE_STEPS_LIMIT 10000000L"
  DUK_SOURCE "${DUK_SOURCE}")
if(NOT DUK_SOURCE MATCHES "DUK_RE_EXECUTE_STEPS_LIMIT 10000000L")
  message(FATAL_ERROR "could not lower DUK_RE_EXECUTE_STEPS_LIMIT in ${DUKTAPE_SOURCE_DIR}/duktape.c")
endif()
file(WRITE ${DUK_OUT}/duktape.c.new "${DUK_SOURCE}")
configure_file(${DUK_OUT}/duktape.c.new ${DUK_OUT}/duktape.c COPYONLY)

add_library(treeplate_duktape STATIC ${DUK_OUT}/duktape.c)
target_include_directories(treeplate_duktape SYSTEM PUBLIC ${DUK_OUT})
# Third-party code: its warnings are not ours to fix.
target_compile_options(treeplate_duktape PRIVATE -w)
set_target_properties(treeplate_duktape PROPERTIES C_STANDARD 99 POSITION_INDEPENDENT_CODE ON)
target_link_libraries(treeplate_duktape PRIVATE m)
# Under the sanitizers (tests/sanitizers.cmake) Duktape keeps ASan and UBSan but not UBSan's pointer-overflow
# check: Duktape adds offsets to the NULL property table of an empty object (`NULL + 0`, e.g. in
# duk_hobject_find_entry, duk_heap_refcount.c, duk_util_bufwriter.c), undefined by the letter of C and
# harmless in practice; those were the only reports test_js_memory and the fuzzers gave. A suppression file
# cannot hide them: with -fno-sanitize-recover a suppressed report still aborts.
if(TREEPLATE_SANITIZE OR TREEPLATE_FUZZ)
  target_compile_options(treeplate_duktape PRIVATE -fno-sanitize=pointer-overflow)
endif()
