add_executable(treeplate-cli cli_main.cpp)
target_link_libraries(treeplate-cli PRIVATE treeplate_core)
