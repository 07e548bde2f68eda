# The Gaussian experiment (paper §4.2): unit tests of its stages, and the CLI-level checks
# against an independent numpy implementation (Debian's python3-numpy, for /usr/bin/python3).
# sample_set_test writes its images with OpenImageIO: a program of its own, IMAGEIO
# (tests/CMakeLists.txt says why).
file(GLOB NDRENDER_EXPERIMENT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(REMOVE_ITEM NDRENDER_EXPERIMENT_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/sample_set_test.cpp)
if(NDRENDER_EXPERIMENT_TESTS)
  ndrender_add_gtest(experiment_tests ${NDRENDER_EXPERIMENT_TESTS})
endif()
ndrender_add_gtest(sample_set_tests ${CMAKE_CURRENT_SOURCE_DIR}/sample_set_test.cpp IMAGEIO)

# Debian's interpreter first: python3-numpy installs for it, and a python3 earlier on PATH
# (pyenv, a venv) may lack numpy.
find_program(NDRENDER_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT NDRENDER_PYTHON3)
  find_program(NDRENDER_PYTHON3 NAMES python3 REQUIRED)
endif()

# interp gaussian (every method) and bhattacharyya vs numpy: 1e-9 (reference_gaussian.py says why).
add_test(NAME GaussianCliMatchesNumpyReference
         COMMAND ${NDRENDER_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/reference_gaussian.py $<TARGET_FILE:ndrender>
                 ${CMAKE_CURRENT_BINARY_DIR}/reference_gaussian)
set_tests_properties(GaussianCliMatchesNumpyReference PROPERTIES PASS_REGULAR_EXPRESSION "PASS: " TIMEOUT 300)

# The experiment on CSV input vs the numpy pipeline: 1e-6 relative.
add_test(NAME ExperimentMatchesNumpyPipeline
         COMMAND ${NDRENDER_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/reference_experiment.py $<TARGET_FILE:ndrender>
                 ${CMAKE_CURRENT_BINARY_DIR}/reference_experiment)
set_tests_properties(ExperimentMatchesNumpyPipeline PROPERTIES PASS_REGULAR_EXPRESSION "PASS: " TIMEOUT 300)
