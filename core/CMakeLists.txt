# vislab_core: the science. No OpenGL, GLFW, glad or ImGui here (a test in tests/core checks it).
file(GLOB_RECURSE VISLAB_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(vislab_core STATIC ${VISLAB_CORE_SOURCES})
target_include_directories(vislab_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(GDCM REQUIRED)           # DICOM series (Debian's libgdcm-dev)
find_package(meshoptimizer REQUIRED)  # mesh decimation, fast (Debian's libmeshoptimizer-dev)
find_package(OpenMesh REQUIRED)       # mesh decimation under the link condition (Debian's libopenmesh-dev)
find_package(embree 3 REQUIRED)       # rays against the meshes in the volume view (Debian's libembree-dev)
target_link_libraries(vislab_core PUBLIC glm::glm PRIVATE vislab::fftw3f ZLIB::ZLIB TBB::tbb nlohmann_json::nlohmann_json
                                                          gdcmMSFF meshoptimizer::meshoptimizer OpenMeshCore OpenMeshTools embree)
target_compile_definitions(vislab_core PUBLIC GLM_FORCE_XYZW_ONLY)
# sqrt and friends need not set errno, and no code here reads floating-point exception flags: that lets the
# compiler vectorise the filter loops and the branch-free selects of the smoke solver (values are unchanged).
target_compile_options(vislab_core PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno -fno-trapping-math>)
add_library(vislab::core ALIAS vislab_core)
