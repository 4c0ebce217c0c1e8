# The Python module's tests (pytest), against numpy, nibabel and the command line (the vislab binary).
# Under a display (Xvfb where there is none), for backend="gpu".
add_test(NAME python COMMAND ${PROJECT_SOURCE_DIR}/tests/app/with_display.sh ${VISLAB_PYTHON_EXECUTABLE} -m pytest -q
                             -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python PROPERTIES ENVIRONMENT
  "VISLAB_BUILD=${CMAKE_BINARY_DIR};VISLAB_BIN=$<TARGET_FILE:vislab>;PYTHONDONTWRITEBYTECODE=1")
