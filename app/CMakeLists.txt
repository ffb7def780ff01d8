add_executable(treeplate-cli cli_main.cpp)
target_link_libraries(treeplate-cli PRIVATE treeplate_core)

if(EXISTS ${CMAKE_SOURCE_DIR}/ui/main_window.cpp) # TEMP while the window is integrated
add_executable(treeplate gui_main.cpp)
target_link_libraries(treeplate PRIVATE treeplate_ui)
endif()
