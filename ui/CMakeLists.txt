# treeplate_ui: the Qt Widgets front end. It renders from the core model; every change goes through
# DocumentSession (and, for edits, the undo stack).
# One folder per part of the window (README, "Layout of the repository"); main_window at the top. Every
# folder is an include directory, so a header is included by its bare name wherever it lives.
set(UI_FOLDERS canvas panels debugger inspector text editing session)
file(GLOB UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
set(UI_INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR})
foreach(folder IN LISTS UI_FOLDERS)
  file(GLOB folder_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.h)
  list(APPEND UI_SOURCES ${folder_sources})
  list(APPEND UI_INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/${folder})
endforeach()
add_library(treeplate_ui STATIC ${UI_SOURCES} ${TREEPLATE_RESOURCES_DIR}/icons/treeplate_icons.qrc)
set_target_properties(treeplate_ui PROPERTIES AUTORCC ON)
target_include_directories(treeplate_ui PUBLIC ${UI_INCLUDE_DIRS})
target_link_libraries(treeplate_ui PUBLIC treeplate_core Qt6::Widgets Qt6::Svg)
# A build run from its tree finds the examples and templates in the source tree (session/data_dirs.cpp).
set_source_files_properties(session/data_dirs.cpp PROPERTIES COMPILE_DEFINITIONS
  TREEPLATE_SOURCE_DATA_DIR="${TREEPLATE_RESOURCES_DIR}")
