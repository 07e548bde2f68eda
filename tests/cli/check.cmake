# `ndrender check SCENE`: the summary of a good scene, and every bad scene of tests/scene/bad/
# rejected with exit code 2 and its expected one-line message (its "// expect: REGEX" first line,
# the same expectation the gtest BadScene checks through load_scene).

ndrender_add_cli_test(CliCheckSummarisesTheDefaultScene EXIT_CODE 0
  PASS "Scene \"paper_fig1\": n = 4, 60 frames at 30 fps, 960×720 pixels, perspective camera fitted to the animation\\. 1 object: 4-cube \\(16 vertices, 32 edges, 2 keys, 1 trail\\)\\. Estimated cost: 32 edges a frame, 1 920 edge draws in all, 30 trail dots, about"
  ARGS check scenes/paper_fig1.json)
ndrender_add_cli_test(CliCheckSummarisesAGaussianScene EXIT_CODE 0
  PASS "paper \\(186 vertices, 195 edges, a Gaussian through 2 keys\\); linear \\("
  ARGS check scenes/gaussians_3d.json)
ndrender_add_cli_test(CliCheckSummarisesASlice EXIT_CODE 0
  PASS "section \\(24 vertices, 96 edges, its section's faces drawn, 2 keys, sliced by a hyperplane through 2 keys\\)"
  ARGS check scenes/slice_24cell.json)
ndrender_add_cli_test(CliCheckSummarisesASchlegelView EXIT_CODE 0
  PASS "perspective camera \\(a Schlegel diagram of facet 7 of hypercube\\) fitted to the animation"
  ARGS check scenes/schlegel_4cube.json)
ndrender_add_cli_test(CliCheckSummarisesAStereographicCamera EXIT_CODE 0
  PASS "stereographic camera fitted to the animation"
  ARGS check scenes/stereographic_120cell.json)
ndrender_add_cli_test(CliCheckSummarisesASliceTour EXIT_CODE 0
  PASS "shell and ball \\(2 400 vertices, 0 edges, 4 keys, a slice tour drawing the points within 0\\.3 of the projection plane\\)"
  ARGS check scenes/slice_tour_4d.json)
ndrender_add_cli_test(CliCheckPrintsAPose EXIT_CODE 0
  PASS "# object 0 'clusters' at frame 12\\.5: R \\(6 × 6\\), world = R·p \\+ t\n-?0\\.[0-9]+ [^#]+\n# t\n0 0 0 0 0 0"
  ARGS check scenes/guided_tour_6d.json --pose 12.5)
ndrender_add_cli_test(CliCheckPoseOfAMissingObject EXIT_CODE 2
  PASS "ndrender: error: --object is 3; expected an object index 0 … 0"
  ARGS check scenes/guided_tour_6d.json --pose 0 --object 3)
ndrender_add_cli_test(CliCheckObjectNeedsPose EXIT_CODE 2
  PASS "--object requires --pose"
  ARGS check scenes/guided_tour_6d.json --object 0)
ndrender_add_cli_test(CliCheckMissingScene EXIT_CODE 2
  PASS "ndrender: error: no/such/scene.json: cannot find the scene file 'no/such/scene.json'; expected an existing file"
  ARGS check no/such/scene.json)

file(GLOB _bad_scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/scene/bad/*.json)
foreach(_scene ${_bad_scenes})
  file(READ ${_scene} _text)
  string(REGEX MATCH "^// expect: [^\n]*" _expect "${_text}")
  string(REGEX REPLACE "^// expect: " "" _expect "${_expect}")
  # A ';' would split the regex into a CMake list of alternatives (any one passing): match any
  # character there instead.
  string(REPLACE ";" "." _expect "${_expect}")
  get_filename_component(_stem ${_scene} NAME_WE)
  string(REPLACE "_" ";" _words "${_stem}")
  set(_name "")
  foreach(_w ${_words})
    string(SUBSTRING ${_w} 0 1 _first)
    string(SUBSTRING ${_w} 1 -1 _rest)
    string(TOUPPER ${_first} _first)
    string(APPEND _name "${_first}${_rest}")
  endforeach()
  ndrender_add_cli_test(CliCheckRejects${_name} EXIT_CODE 2 PASS "ndrender: error: [^\n]*${_expect}"
    ARGS check ${_scene})
endforeach()

# Every error in one pass, in the order of the file, one line each: the text's (an unknown key
# before a type error the parser met first), or when it has none the values' (object by object);
# render says the first only.
ndrender_add_cli_test(CliCheckReportsEveryErrorInFileOrder EXIT_CODE 2
  PASS "^ndrender: error: [^\n]*three_errors.json:3:3: /colour: unknown key \"colour\"[^\n]*\nndrender: error: [^\n]*three_errors.json:4:22: /image/width: [^\n]*\n\\[exit 2\\]"
  ARGS check tests/cli/data/check/three_errors.json)
ndrender_add_cli_test(CliCheckReportsEveryValueError EXIT_CODE 2
  PASS "^ndrender: error: [^\n]*:3:22: /image/width: [^\n]*\nndrender: error: [^\n]*:4:59: /objects/0/style/opacity: [^\n]*\nndrender: error: [^\n]*:5:56: /objects/1/shape/scale: [^\n]*\n\\[exit 2\\]"
  ARGS check tests/cli/data/check/value_errors.json)

# Hostile scene files: each ends with exit 2 and one line at its place, never a crash,
# a hang or exit 4. A scene must be a regular file: not a folder, a device or a FIFO.
ndrender_add_cli_test(CliCheckSceneIsAFolder EXIT_CODE 2
  PASS "ndrender: error: tests/scene/bad: the scene file 'tests/scene/bad' is a folder. expected a file\n\\[exit 2\\]"
  ARGS check tests/scene/bad)
ndrender_add_cli_test(CliCheckSceneIsADevice EXIT_CODE 2
  PASS "ndrender: error: /dev/zero: the scene file '/dev/zero' is a device, not a regular file. expected a file\n\\[exit 2\\]"
  ARGS check /dev/zero)
add_test(NAME CliCheckSceneIsAFifo
         COMMAND bash -c "d=$(mktemp -d) && mkfifo \"$d/s.json\" && \"$0\" 2 \"$1\" check \"$d/s.json\"; r=$?; rm -rf \"$d\"; exit $r"
                 ${PROJECT_SOURCE_DIR}/tests/cli/expect_exit.sh $<TARGET_FILE:ndrender>)
math(EXPR _hang "30 * ${NDRENDER_HANG_TIMEOUT_FACTOR}")
set_tests_properties(CliCheckSceneIsAFifo PROPERTIES TIMEOUT ${_hang}
  PASS_REGULAR_EXPRESSION "s\\.json' is a FIFO, not a regular file. expected a file\n\\[exit 2\\]")

# 30 000 nested arrays (a SIGSEGV in the recursive reader) and 40 siblings 10 000 deep (4.3 GB):
# both stop at the 65th level, at line:col, in one pass. Generated at configure time.
string(REPEAT "[" 30000 _open)
string(REPEAT "]" 30000 _close)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/deep_30000.json
     "{\"dim\":4,\"objects\":[{\"shape\":\"hypercube\",\"keys\":${_open}${_close}}]}")
string(REPEAT "[" 10000 _open)
string(REPEAT "]" 10000 _close)
string(REPEAT ",${_open}${_close}" 39 _more)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/deep_siblings.json
     "{\"dim\":4,\"objects\":[{\"shape\":\"hypercube\",\"keys\":[${_open}${_close}${_more}]}]}")
foreach(_deep deep_30000 deep_siblings)
  ndrender_add_cli_test(CliCheckRejectsNesting-${_deep} EXIT_CODE 2
    PASS "ndrender: error: [^\n]*${_deep}\\.json:1:110: the arrays and objects nest deeper than 64 levels here. expected at most 64\n\\[exit 2\\]"
    ARGS check ${CMAKE_CURRENT_BINARY_DIR}/${_deep}.json)
  math(EXPR _hang "20 * ${NDRENDER_HANG_TIMEOUT_FACTOR}")
  set_tests_properties(CliCheckRejectsNesting-${_deep} PROPERTIES TIMEOUT ${_hang})
endforeach()

# The NUL-after-a-comment scene made `check` loop forever: it must end (the bad-scene corpus above
# checks its message); a scene's own limit on time makes a hang a failure, not a stuck CI.
math(EXPR _hang "20 * ${NDRENDER_HANG_TIMEOUT_FACTOR}")
set_tests_properties(CliCheckRejectsNulAfterComment PROPERTIES TIMEOUT ${_hang})
ndrender_add_one_line_test(CliRenderReportsTheFirstErrorOnly EXIT_CODE 2
  PASS "^ndrender: error: [^\n]*three_errors.json:3:3: /colour: unknown key \"colour\" at the top level"
  ARGS render tests/cli/data/check/three_errors.json)

# The time model (scene/scene_limits.h): a frame estimated at more than 30 s of one core's time is
# a warning with the estimate; a quick frame is none.
ndrender_add_cli_test(CliCheckWarnsOfASlowFrame EXIT_CODE 0
  PASS "ndrender: warning: [^\n]*slow_frame\\.json: one frame is estimated at about [3-9][0-9] s of one core's time \\(1 200 edges, 720 faces, 600 dots, 8000×8000 pixels\\), over 30 s; expected a first look at one small frame"
  ARGS check tests/cli/data/slow_frame.json)
ndrender_add_cli_test(CliCheckGivesTheFrameTimeWithoutWarning EXIT_CODE 0
  PASS "s of one core's time for the costliest frame\\."
  ARGS check scenes/cell120_cells.json)
set_tests_properties(CliCheckGivesTheFrameTimeWithoutWarning PROPERTIES
                     FAIL_REGULAR_EXPRESSION "warning")
