# Numeric options refuse nonsense (cli/number_option.h): NaN, infinity, an empty
# text or garbage in any numeric option is exit 2 with one line naming the option, the text and
# the range; ranges read as integers ("1 to 16384"), not as 309-digit doubles.
set(_scene tests/golden/tesseract_trail/scene.json)
set(_g ${NDRENDER_SOURCE_DIR}/tests/cli/data/gaussian)
set(_rot tests/cli/data/rotation)
set(_csv ${NDRENDER_SOURCE_DIR}/tests/experiment/data)

# The range of --width and --height in each command that has them.
ndrender_add_one_line_test(NumericWidthZero EXIT_CODE 2
  PASS "^ndrender: error: --width is 0. expected an integer from 1 to 16384\n\\[exit 2\\]\n$"
  ARGS render ${_scene} --width 0)
ndrender_add_one_line_test(NumericPovWidthTooLarge EXIT_CODE 2
  PASS "^ndrender: error: --width is 99999. expected an integer from 1 to 16384\n"
  ARGS export pov ${_scene} --width 99999)
ndrender_add_one_line_test(NumericFramesHeightNegative EXIT_CODE 2
  PASS "^ndrender: error: --height is -1. expected an integer from 1 to 16384\n"
  ARGS frames ${_scene} --height=-1)

# NaN, empty and garbage in several options of several subcommands.
ndrender_add_one_line_test(NumericCompareFailNaN EXIT_CODE 2
  PASS "^ndrender: error: --fail is nan. expected a finite number ≥ 0\n"
  ARGS compare tests/golden/tesseract_trail/reference ${_scene} --fail nan)
ndrender_add_one_line_test(NumericCompareFailPercentRange EXIT_CODE 2
  PASS "^ndrender: error: --fail-percent is 150. expected a finite number in .0, 100.\n"
  ARGS compare tests/golden/tesseract_trail/reference ${_scene} --fail-percent 150)
# (An empty argument cannot pass through a CMake list: a shell gives it.)
add_test(NAME NumericInterpGaussianAtEmpty
  COMMAND sh -c "\"$0\" \"$1\" \"$2\" interp gaussian --from ${_g}/g0.json --to ${_g}/g1.json --at ''"
          ${PROJECT_SOURCE_DIR}/tests/cli/expect_one_line.sh 2 $<TARGET_FILE:ndrender>)
set_tests_properties(NumericInterpGaussianAtEmpty PROPERTIES
  PASS_REGULAR_EXPRESSION "^ndrender: error: --at is empty. expected a finite number\n.exit 2.\n$")
ndrender_add_one_line_test(NumericInterpRotationAtGarbage EXIT_CODE 2
  PASS "^ndrender: error: --at is \"0.5x\". expected a finite number\n"
  ARGS interp rotation --to ${_rot}/quarter_turn_z.txt --at 0.5x)
ndrender_add_one_line_test(NumericInterpRotationAtNaN EXIT_CODE 2
  PASS "^ndrender: error: --at is nan. expected a finite number\n"
  ARGS interp rotation --keys ${_rot}/keys3.json --at nan)
ndrender_add_one_line_test(NumericExperimentStepNaN EXIT_CODE 2
  PASS "^ndrender: error: --step is nan. expected a finite number in .0, 1.\n"
  ARGS experiment gaussian --a ${_csv}/a.csv --b ${_csv}/b.csv --middle ${_csv}/middle.csv --step nan -o ${PROJECT_BINARY_DIR}/test_output/never)
ndrender_add_one_line_test(NumericExperimentPcaGarbage EXIT_CODE 2
  PASS "^ndrender: error: --pca is \"four\". expected an integer ≥ 0\n"
  ARGS experiment gaussian --a ${_csv}/a.csv --b ${_csv}/b.csv --middle ${_csv}/middle.csv --pca four -o ${PROJECT_BINARY_DIR}/test_output/never)
ndrender_add_one_line_test(NumericRenderThreadsNegative EXIT_CODE 2
  PASS "^ndrender: error: --threads is -1. expected an integer ≥ 0\n"
  ARGS render ${_scene} --threads=-1)
ndrender_add_one_line_test(NumericRenderBitsNotAChoice EXIT_CODE 2
  PASS "^ndrender: error: --bits is 12. expected 8 or 16\n"
  ARGS render ${_scene} --bits 12)
ndrender_add_one_line_test(NumericGltfMaxKeysNotAnInteger EXIT_CODE 2
  PASS "^ndrender: error: --max-keys is 2.5. expected an integer from 2 to 4096\n"
  ARGS export gltf ${_scene} -o ${PROJECT_BINARY_DIR}/test_output/never.glb --max-keys 2.5)
ndrender_add_one_line_test(NumericPovJobsInfinite EXIT_CODE 2
  PASS "^ndrender: error: --jobs is inf. expected an integer from 1 to 256\n"
  ARGS export pov ${_scene} --jobs inf)

# The rule on every numeric option of every subcommand (found from their --help).
add_test(NAME NumericOptionsAllRefuseNonsense
  COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/numeric_options.sh $<TARGET_FILE:ndrender>
          ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test_output/cli/numeric_options)
set_tests_properties(NumericOptionsAllRefuseNonsense PROPERTIES
  PASS_REGULAR_EXPRESSION "checked [0-9]+ values of [0-9]+ numeric options in 10 subcommands: 0 failures\n$")
