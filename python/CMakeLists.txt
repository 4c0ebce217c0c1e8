# The Python module: `import vislab` with PYTHONPATH=<build>/python (README: Python). _vislab links the same
# vislab_core and the command line's render scene; the package's .py files are copied beside it.
# Debian's interpreter, whose numpy, pytest and pybind11 the Makefile installs (a python3 earlier on PATH may lack them).
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)
set(VISLAB_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)  # what tests/python runs pytest with

file(GLOB VISLAB_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(_vislab ${VISLAB_PYTHON_SOURCES})
target_link_libraries(_vislab PRIVATE vislab_cli_frames vislab_cli_scene vislab_settings vislab::core)
set(VISLAB_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/vislab)
set_target_properties(_vislab PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${VISLAB_PYTHON_DIR})

file(GLOB VISLAB_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vislab/*.py ${CMAKE_CURRENT_SOURCE_DIR}/vislab/*.pyi)
# The package's Python files beside the module, copied again whenever one changes (not only when the module links).
set(VISLAB_PYTHON_COPIES)
foreach(f ${VISLAB_PYTHON_FILES})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${VISLAB_PYTHON_DIR}/${name} COMMAND ${CMAKE_COMMAND} -E copy ${f} ${VISLAB_PYTHON_DIR}/${name}
                     DEPENDS ${f})
  list(APPEND VISLAB_PYTHON_COPIES ${VISLAB_PYTHON_DIR}/${name})
endforeach()
add_custom_target(vislab_python_files ALL DEPENDS ${VISLAB_PYTHON_COPIES})
add_dependencies(_vislab vislab_python_files)
# The type stubs, written from the settings rows of the module just built.
add_custom_command(TARGET _vislab POST_BUILD COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_stubs.py
                                                     ${VISLAB_PYTHON_DIR})
