# `ndrender experiment gaussian` as a user runs it: on the committed POV-Ray face set
# (tests/data/faces, renderer/tools/make_face_dataset.sh), on the CSV fixture, and its bad inputs.
# The numbers are checked against numpy in tests/experiment (ExperimentMatchesNumpyPipeline).
# PASS regexes write '.' for a literal [ or ] (CMake does not split lists inside brackets).
set(_faces ${NDRENDER_SOURCE_DIR}/tests/data/faces)
set(_csv ${NDRENDER_SOURCE_DIR}/tests/experiment/data)
set(_out ${CMAKE_CURRENT_BINARY_DIR}/experiment_out)
file(MAKE_DIRECTORY ${_out})

ndrender_add_cli_test(ExperimentGaussianOnTheFaceSet EXIT_CODE 0
  PASS "samples: A 45, B 45, middle 45. dimension 896 -> 11\nmethod +argmin x +min distance\npaper +[0-9.]+ +[0-9.e+-]+\nlinear +[0-9.]+ +[0-9.e+-]+\n(.*\n)*wrote [^\n]*distances.csv and [^\n]*distances.png"
  ARGS experiment gaussian --a ${_faces}/a --b ${_faces}/b --middle ${_faces}/middle -o ${_out}/faces)
ndrender_add_cli_test(ExperimentGaussianOnCsv EXIT_CODE 0
  PASS "samples: A 40, B 40, middle 40. dimension 8 -> 4\n(.*\n)*paper-matched +[0-9.]+ +[0-9.e+-]+\n"
  ARGS experiment gaussian --a ${_csv}/a.csv --b ${_csv}/b.csv --middle ${_csv}/middle.csv --pca 4 --step 0.1
       -o ${_out}/csv)
# 45 images of 896 pixels span at most 44 dimensions: without PCA the covariance is singular.
ndrender_add_cli_test(ExperimentGaussianSingularCovariance EXIT_CODE 2
  PASS "set A \\([^\n]*faces/a\\): the sample covariance of 45 samples in 896 dimensions is singular. 45 samples span at most 44 of the 896 dimensions: use --pca K with K < 45\n\\[exit 2\\]"
  ARGS experiment gaussian --a ${_faces}/a --b ${_faces}/b --middle ${_faces}/middle --pca 0 -o ${_out}/singular)
ndrender_add_cli_test(ExperimentGaussianTooManyComponents EXIT_CODE 2
  PASS "--pca 200: expected 1 to 134 components for 135 samples of dimension 896"
  ARGS experiment gaussian --a ${_faces}/a --b ${_faces}/b --middle ${_faces}/middle --pca 200 -o ${_out}/k)
ndrender_add_cli_test(ExperimentGaussianMissingSet EXIT_CODE 2
  PASS "nope: no such file or folder. expected a folder of images or a CSV file"
  ARGS experiment gaussian --a ${_csv}/a.csv --b ${_csv}/nope --middle ${_csv}/middle.csv -o ${_out}/missing)
ndrender_add_cli_test(ExperimentGaussianBadCsv EXIT_CODE 2
  PASS "bad_samples.csv:3:3: 'five' is not a number. expected comma-separated numbers"
  ARGS experiment gaussian --a ${NDRENDER_SOURCE_DIR}/tests/cli/data/gaussian/bad_samples.csv --b ${_csv}/b.csv
       --middle ${_csv}/middle.csv -o ${_out}/badcsv)
ndrender_add_cli_test(ExperimentGaussianMixedDimensions EXIT_CODE 2
  PASS "b.csv: samples have 8 values but [^\n]*faces/a's have 896. expected one dimension for all three sets"
  ARGS experiment gaussian --a ${_faces}/a --b ${_csv}/b.csv --middle ${_csv}/middle.csv -o ${_out}/mixed)
ndrender_add_cli_test(ExperimentGaussianBadStep EXIT_CODE 2
  PASS "--step is 0. expected a finite number in \\(0, 1.\n"
  ARGS experiment gaussian --a ${_csv}/a.csv --b ${_csv}/b.csv --middle ${_csv}/middle.csv --step 0 -o ${_out}/step)
ndrender_add_cli_test(ExperimentGaussianUnwritableOutput EXIT_CODE 3
  PASS "/proc/ndrender-no-such-dir: cannot create the output folder"
  ARGS experiment gaussian --a ${_csv}/a.csv --b ${_csv}/b.csv --middle ${_csv}/middle.csv --pca 4 --step 0.5
       -o /proc/ndrender-no-such-dir)
