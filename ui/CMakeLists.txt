# treeplate_ui: the Qt Widgets front end. It renders from the core model; every change goes through
# DocumentSession (and, for edits, the undo stack).
file(GLOB UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(treeplate_ui STATIC ${UI_SOURCES} ${TREEPLATE_RESOURCES_DIR}/icons/treeplate_icons.qrc)
set_target_properties(treeplate_ui PROPERTIES AUTORCC ON)
target_include_directories(treeplate_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(treeplate_ui PUBLIC treeplate_core Qt6::Widgets Qt6::Svg)
# A build run from its tree finds the examples and templates in the source tree (data_dirs.cpp).
set_source_files_properties(data_dirs.cpp PROPERTIES COMPILE_DEFINITIONS
  TREEPLATE_SOURCE_DATA_DIR="${TREEPLATE_RESOURCES_DIR}")
