add_executable(treeplate-cli cli_main.cpp)
target_link_libraries(treeplate-cli PRIVATE treeplate_core)

add_executable(treeplate gui_main.cpp)
target_link_libraries(treeplate PRIVATE treeplate_ui)
