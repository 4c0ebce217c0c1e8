find_package(benchmark REQUIRED)
# One Google Benchmark program per hot path; `make bench` runs them all.
file(GLOB VISLAB_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${VISLAB_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE vislab::core benchmark::benchmark)
endforeach()
