find_package(doctest REQUIRED)
# Tests of the GL layer (program building, includes, hot reload) in a hidden window, and of the built
# binary (CLI round trips, GUI screenshots). Both run under Xvfb when no DISPLAY is set.
add_executable(test_gl test_gl.cpp ../core/main.cpp)
target_link_libraries(test_gl PRIVATE vislab_gl doctest::doctest)
target_compile_definitions(test_gl PRIVATE VISLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME gl COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/with_display.sh $<TARGET_FILE:test_gl>)
# llvmpipe without its worker threads: LeakSanitizer's check at exit stops every thread, and a Mesa thread still
# winding down once crashed its tracer (signal 11, all tests passed) on a loaded machine; the GL tests are small.
set_tests_properties(gl PROPERTIES ENVIRONMENT "LP_NUM_THREADS=0")

file(GLOB VISLAB_BINARY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_bin_*.cpp)
add_executable(test_binary ${VISLAB_BINARY_TESTS} ../core/main.cpp)
target_link_libraries(test_binary PRIVATE vislab_settings vislab_video vislab::core doctest::doctest
                                          nlohmann_json::nlohmann_json)
target_compile_definitions(test_binary PRIVATE VISLAB_BINARY="$<TARGET_FILE:vislab>" VISLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_binary vislab)
add_test(NAME binary COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/with_display.sh $<TARGET_FILE:test_binary>)
# File > Record video clicked through as a user does (XTEST), the video checked whole.
add_test(NAME gui_record_menu COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/with_display.sh /usr/bin/python3
         ${CMAKE_CURRENT_SOURCE_DIR}/record_menu.py $<TARGET_FILE:vislab>)
# Seeds placed by gesture (Shift+drag draws the rake, Shift+click adds a point), with XTEST.
add_test(NAME gui_seed_gestures COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/with_display.sh /usr/bin/python3
         ${CMAKE_CURRENT_SOURCE_DIR}/seed_gestures.py $<TARGET_FILE:vislab>)
# File > Open through the one file browser, clicked as a user does (XTEST).
add_test(NAME gui_open_menu COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/with_display.sh /usr/bin/python3
         ${CMAKE_CURRENT_SOURCE_DIR}/open_menu.py $<TARGET_FILE:vislab>)
# The Keyframes panel clicked through (open it, Orbit 360, Play), the kept session checked.
add_test(NAME gui_keyframes_panel COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/with_display.sh /usr/bin/python3
         ${CMAKE_CURRENT_SOURCE_DIR}/keyframes_panel.py $<TARGET_FILE:vislab>)
# The XTEST scripts move the pointer and the focus of the display they share with the lab's other windows (xvfb-run
# around ctest): under ctest -j the tests that open windows run one at a time.
set_tests_properties(gl binary gui_record_menu gui_seed_gestures gui_open_menu gui_keyframes_panel
                     PROPERTIES RESOURCE_LOCK display)
