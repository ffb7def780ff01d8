# treeplate_ui: the Qt Widgets front end (the GUI issue fills it in).
add_library(treeplate_ui STATIC placeholder.cpp)
target_link_libraries(treeplate_ui PUBLIC treeplate_core Qt6::Widgets)
