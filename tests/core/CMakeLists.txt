find_package(doctest REQUIRED)
file(GLOB VISLAB_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_core ${VISLAB_CORE_TESTS})
target_link_libraries(test_core PRIVATE vislab::core doctest::doctest)
# White-box tests reach the core's private headers (core/src/render/ray_packets.h).
target_include_directories(test_core PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_compile_definitions(test_core PRIVATE VISLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME core COMMAND test_core)
# The boundary that never bends: core includes no OpenGL, GLFW, glad or ImGui header.
add_test(NAME core_is_pure COMMAND sh -c "! grep -rnE '#[[:space:]]*include[[:space:]]*[<\"](glad/|GLFW/|imgui|backends/|GL/)' core"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
