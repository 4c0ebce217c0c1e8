# libFuzzer targets (clang only): `make fuzz` configures build-fuzz with clang and runs each for a bounded time.
# The app's settings and sessions, without GL: the lab's own library (app/settings).
if(NOT TARGET vislab_settings)
  add_subdirectory(${PROJECT_SOURCE_DIR}/app/settings ${CMAKE_CURRENT_BINARY_DIR}/settings)
endif()

add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE vislab_settings)

set(VISLAB_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
# One volume target; the format's extension comes from the environment (the Makefile runs it for each).
add_executable(fuzz_volume fuzz_volume.cpp)
target_compile_options(fuzz_volume PRIVATE ${VISLAB_FUZZ_FLAGS})
target_link_options(fuzz_volume PRIVATE ${VISLAB_FUZZ_FLAGS})
target_link_libraries(fuzz_volume PRIVATE vislab::core)
set(kind 0)
foreach(name npymem tf tf2d session preset shadertoy glsl stvol)
  add_executable(fuzz_${name} fuzz_text.cpp)
  target_compile_definitions(fuzz_${name} PRIVATE VISLAB_FUZZ_KIND=${kind})
  target_compile_options(fuzz_${name} PRIVATE ${VISLAB_FUZZ_FLAGS})
  target_link_options(fuzz_${name} PRIVATE ${VISLAB_FUZZ_FLAGS})
  target_link_libraries(fuzz_${name} PRIVATE vislab_settings)
  math(EXPR kind "${kind} + 1")
endforeach()
