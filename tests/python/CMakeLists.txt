# The Python module's tests (pytest), against numpy, nibabel and the command line (the vislab binary).
add_test(NAME python COMMAND ${VISLAB_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python PROPERTIES ENVIRONMENT
  "VISLAB_BUILD=${CMAKE_BINARY_DIR};VISLAB_BIN=$<TARGET_FILE:vislab>;PYTHONDONTWRITEBYTECODE=1")
