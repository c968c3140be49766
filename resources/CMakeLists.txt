# resources/: icons and the .qrc compiled into the GUI. An OBJECT library, so the
# resource initialiser is linked into every consumer directly (no Q_INIT_RESOURCE).
add_library(waterline_resources OBJECT waterline.qrc)
set_target_properties(waterline_resources PROPERTIES AUTORCC ON)
target_link_libraries(waterline_resources PRIVATE Qt6::Core)
