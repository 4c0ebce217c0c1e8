# The lab's model and settings without a window (app/settings, app/model): sessions, the settings tables, undo,
# the 2D pipeline, the volume pipeline, the ShaderToy import, the ParaView hand-off.
find_package(doctest REQUIRED)
file(GLOB VISLAB_MODEL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_model ${VISLAB_MODEL_TESTS} ${PROJECT_SOURCE_DIR}/tests/core/main.cpp)
target_link_libraries(test_model PRIVATE vislab_lab_model vislab_settings vislab::core doctest::doctest
                                         nlohmann_json::nlohmann_json)
target_compile_definitions(test_model PRIVATE VISLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME model COMMAND test_model)
# The layers of app/: settings/ includes only itself and the core, model/ only settings/, itself and the core (no
# OpenGL, GLFW, ImGui or views), so neither can take part in an include cycle with the GL side.
add_test(NAME app_layers
         COMMAND sh -c "! grep -nE '#[[:space:]]*include[[:space:]]*\"' app/settings/* | grep -vE '\"(settings|vislab)/' && ! grep -nE '#[[:space:]]*include[[:space:]]*[<\"]' app/model/* | grep -E '[<\"](gl/|views/|shell/|panels/|widgets/|cli/|imgui|GLFW/|glad/)'"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
