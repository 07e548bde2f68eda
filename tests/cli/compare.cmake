# `ndrender compare REF_DIR SCENE|FRAMES_DIR`: the users' golden-image check, on the project's own
# golden cases. Exit 0: all frames match; 1: some differ (a lines per frame, a diff image each);
# 2: bad input.
set(_golden ${PROJECT_SOURCE_DIR}/tests/golden)
set(_out ${PROJECT_BINARY_DIR}/test_output/cli/compare)

ndrender_add_cli_test(CliCompareSceneMatchesItsReferences EXIT_CODE 0
  PASS "^compared 6 frames with [^\n]*tesseract_trail/reference: 0 differ \\(tolerance: 0\\.007843 per channel, 0\\.05 % of pixels\\)"
  ARGS compare ${_golden}/tesseract_trail/reference ${_golden}/tesseract_trail/scene.json --diff-dir ${_out}/scene)
ndrender_add_cli_test(CliCompareFramesFolderMatches EXIT_CODE 0 PASS "compared 4 frames [^\n]*: 0 differ"
  ARGS compare ${_golden}/cell24_hue/reference ${_golden}/cell24_hue/reference --diff-dir ${_out}/same)
# Another scene's frames: every frame differs, and the two frames it lacks are missing.
ndrender_add_cli_test(CliCompareReportsEachDifferingFrame EXIT_CODE 1
  PASS "frame_0000\\.png: [0-9]+ of 19200 pixels [^\n]* differ; max difference [^\n]*; diff [^\n]*frame_0000\\.diff\\.png\n[^\n]*\n[^\n]*\n[^\n]*\nframe_0004\\.png: missing in [^\n]*\nframe_0005\\.png: missing in [^\n]*\ncompared 6 frames [^\n]*: 6 differ"
  ARGS compare ${_golden}/tesseract_trail/reference ${_golden}/cell24_hue/reference --diff-dir ${_out}/differ)
# Tolerances from the command line: anything passes with --fail 1.
ndrender_add_cli_test(CliCompareFailThreshold EXIT_CODE 0 PASS "compared 3 frames [^\n]*: 0 differ \\(tolerance: 1 per channel"
  ARGS compare ${_golden}/clip_behind_eye/reference ${_golden}/gaussians_paper/reference --fail 1 --diff-dir ${_out}/fail)
# A size mismatch is a difference, never a pass.
add_test(NAME CliCompareSizeMismatchDiffers
  COMMAND sh -c "rm -rf '${_out}/small' && \"$0\" render '${_golden}/tesseract_trail/scene.json' -o '${_out}/small' --width 80 --height 60 -q --frames 0 && \
\"$0\" compare '${_golden}/tesseract_trail/reference' '${_out}/small' --diff-dir '${_out}/small_diff'; echo exit=$?" $<TARGET_FILE:ndrender>)
set_tests_properties(CliCompareSizeMismatchDiffers PROPERTIES
  PASS_REGULAR_EXPRESSION "frame_0000\\.png: size differs: 80×60×3 channels, reference 160×120×3[^\n]*\n[^\n]*missing[^\n]*\n(.*\n)*exit=1\n$")

ndrender_add_cli_test(CliCompareNoReferences EXIT_CODE 2 PASS "ndrender: error: [^\n]*: no reference frames"
  ARGS compare ${_golden} ${_golden}/tesseract_trail/scene.json)
ndrender_add_cli_test(CliCompareMissingFolder EXIT_CODE 2 PASS "ndrender: error: no/such/dir: not a folder of frames"
  ARGS compare no/such/dir ${_golden}/tesseract_trail/scene.json)
ndrender_add_cli_test(CliCompareBadScene EXIT_CODE 2 PASS "ndrender: error: no/such\\.json"
  ARGS compare ${_golden}/tesseract_trail/reference no/such.json)

# A truncated PNG is one error line naming the file, not libpng's own lines besides it.
set(_trunc ${_out}/truncated)
add_test(NAME CliCompareTruncatedPngIsOneLine
  COMMAND sh -c "rm -rf '${_trunc}' && mkdir -p '${_trunc}' && \
head -c 2000 '${_golden}/tesseract_trail/reference/frame_0000.png' > '${_trunc}/frame_0000.png' && \
\"$0\" compare '${_golden}/tesseract_trail/reference' '${_trunc}' --diff-dir '${_trunc}/diff' 2>&1; echo exit=$?"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliCompareTruncatedPngIsOneLine PROPERTIES
  PASS_REGULAR_EXPRESSION "^ndrender: error: [^\n]*truncated/frame_0000\\.png: cannot read the image: truncated inside the IDAT chunk at byte [0-9]+ \\(the file has 2000 bytes\\)\nexit=2\n$")
