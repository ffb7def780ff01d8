# treeplate_core: plain C++ (no Qt). Model, loader, expander, compiler, executor, trace, writer, layout.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# The built-in template library is compiled in, so a tool works wherever it is copied.
file(GLOB BUILTIN_TEMPLATE_FILES CONFIGURE_DEPENDS ${TREEPLATE_RESOURCES_DIR}/templates/*.yaml)
set(BUILTIN_CPP ${CMAKE_CURRENT_BINARY_DIR}/builtin_templates_data.cpp)
string(REPLACE ";" "|" BUILTIN_TEMPLATE_LIST "${BUILTIN_TEMPLATE_FILES}")
add_custom_command(
  OUTPUT ${BUILTIN_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${BUILTIN_CPP} "-DFILES=${BUILTIN_TEMPLATE_LIST}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_templates.cmake
  DEPENDS ${BUILTIN_TEMPLATE_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_templates.cmake
  COMMENT "Embedding the built-in template library" VERBATIM)

add_subdirectory(duktape)

# The version header (version_info.cpp reads it): the project's version and the libraries' versions.
if(NOT yaml-cpp_VERSION) # an install without yaml-cpp's CMake version file: its pkg-config file says
  pkg_check_modules(YAML_CPP_PC QUIET yaml-cpp)
  set(yaml-cpp_VERSION "${YAML_CPP_PC_VERSION}")
endif()
configure_file(treeplate_version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/treeplate_version.h @ONLY)

add_library(treeplate_core STATIC ${CORE_SOURCES} ${BUILTIN_CPP})
target_include_directories(treeplate_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(treeplate_core PUBLIC yaml-cpp PRIVATE PkgConfig::GV treeplate_duktape)
