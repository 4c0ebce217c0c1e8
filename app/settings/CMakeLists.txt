# The lab's settings without OpenGL: AppState and its tables (state.h, view_fields.h, raycaster_fields.h), sessions
# (session.h) and the panels' names and help texts; the model, the views, the shell, the CLI and the fuzz targets
# build on it.
file(GLOB VISLAB_SETTINGS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vislab_settings STATIC ${VISLAB_SETTINGS_SOURCES})
target_include_directories(vislab_settings PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(vislab_settings PUBLIC vislab::core PRIVATE nlohmann_json::nlohmann_json)
