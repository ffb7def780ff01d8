# treeplate_ui: the Qt Widgets front end. It renders from the core model; every change goes through
# DocumentSession (and, for edits, the undo stack).
file(GLOB UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(treeplate_ui STATIC ${UI_SOURCES} ${TREEPLATE_RESOURCES_DIR}/treeplate.qrc)
set_target_properties(treeplate_ui PROPERTIES AUTORCC ON)
target_include_directories(treeplate_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(treeplate_ui PUBLIC treeplate_core Qt6::Widgets Qt6::Svg)
# File > Open Example finds the examples here when they are not installed beside the program.
target_compile_definitions(treeplate_ui PRIVATE TREEPLATE_SOURCE_EXAMPLES="${TREEPLATE_RESOURCES_DIR}/examples")
