# `ndrender check SCENE`: the summary of a good scene, and every bad scene of tests/scene/bad/
# rejected with exit code 2 and its expected one-line message (its "// expect: REGEX" first line,
# the same expectation the gtest BadScene checks through load_scene).

ndrender_add_cli_test(CliCheckSummarisesTheDefaultScene EXIT_CODE 0
  PASS "Scene \"paper_fig1\": n = 4, 60 frames at 30 fps, 960×720 pixels, perspective camera fitted to the animation\\. 1 object: 4-cube \\(16 vertices, 32 edges, 2 keys, 1 trail\\)\\. Estimated cost: 32 edges a frame, 1 920 edge draws in all, 30 trail dots, about"
  ARGS check scenes/paper_fig1.json)
ndrender_add_cli_test(CliCheckSummarisesAGaussianScene EXIT_CODE 0
  PASS "paper \\(186 vertices, 195 edges, a Gaussian through 2 keys\\); linear \\("
  ARGS check scenes/gaussians_3d.json)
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
