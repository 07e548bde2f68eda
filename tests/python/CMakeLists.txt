# The Python module's tests (renderer/python): pytest under Debian's python3, one ctest test per
# test file, in the release pass only (the module is not built with NDRENDER_SANITIZE).
# Each runs with PYTHONPATH at the built package (build/python) and NDRENDER_EXE at the CLI, which
# the tests compare against.
if(NOT NDRENDER_BUILD_PYTHON)
  return()
endif()

set(_env
  "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
  "PYTHONDONTWRITEBYTECODE=1"
  "NDRENDER_EXE=$<TARGET_FILE:ndrender>"
  "NDRENDER_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "NDRENDER_BINARY_DIR=${PROJECT_BINARY_DIR}")

file(GLOB _python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test_file ${_python_tests})
  get_filename_component(name ${test_file} NAME_WE)
  add_test(NAME python_${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider -rs ${test_file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python_${name} PROPERTIES ENVIRONMENT "${_env}")
endforeach()

# The quickstart notebook, executed headless (jupyter-nbconvert with the python3 kernel of
# python3-ipykernel); skipped, with a message, where either is missing.
add_test(NAME python_notebook
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_notebook.sh
                 ${PROJECT_SOURCE_DIR}/scenes/notebooks/quickstart.ipynb
                 ${PROJECT_BINARY_DIR}/test_output/notebooks)
set_tests_properties(python_notebook PROPERTIES ENVIRONMENT "${_env}" SKIP_RETURN_CODE 77)
