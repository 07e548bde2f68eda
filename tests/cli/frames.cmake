# `ndrender frames SCENE`: which frames a shard covers, and --check naming missing ones. The
# output folder is one that does not exist, so nothing is written (listing needs no files).
set(_scene tests/farm/tiny_animation.json)  # 10 frames
set(_out /nonexistent/ndr-farm)

ndrender_add_cli_test(CliFramesListsAShard EXIT_CODE 0
  PASS "^1 /nonexistent/ndr-farm/frame_0001\\.png\n5 /nonexistent/ndr-farm/frame_0005\\.png\n9 /nonexistent/ndr-farm/frame_0009\\.png\n\\[exit 0\\]"
  ARGS frames ${_scene} -o ${_out} --shard 1/4)
ndrender_add_cli_test(CliFramesShardsANarrowedRange EXIT_CODE 0
  PASS "^5 [^\n]*frame_0005\\.png\n8 [^\n]*frame_0008\\.png\n\\[exit 0\\]"
  ARGS frames ${_scene} -o ${_out} --frames 3-8 --shard 2/3)
ndrender_add_cli_test(CliFramesShardBeyondTheFrameCountIsEmpty EXIT_CODE 0
  PASS "^\\[exit 0\\]"
  ARGS frames ${_scene} -o ${_out} --shard 12/13)
ndrender_add_cli_test(CliFramesShardFromSlurmEnvironment EXIT_CODE 0
  PASS "^3 [^\n]*frame_0003\\.png\n7 [^\n]*frame_0007\\.png\n\\[exit 0\\]"
  ARGS frames ${_scene} -o ${_out})
# --array=1-4: task 4 is shard 3 of 4.
set_tests_properties(CliFramesShardFromSlurmEnvironment PROPERTIES ENVIRONMENT
  "SLURM_ARRAY_TASK_ID=4;SLURM_ARRAY_TASK_COUNT=4;SLURM_ARRAY_TASK_MIN=1;SLURM_ARRAY_TASK_MAX=4;SLURM_ARRAY_TASK_STEP=1")
ndrender_add_cli_test(CliFramesExplicitShardBeatsTheEnvironment EXIT_CODE 0
  PASS "^0 [^\n]*frame_0000\\.png\n5 [^\n]*frame_0005\\.png\n\\[exit 0\\]"
  ARGS frames ${_scene} -o ${_out} --shard 0/5)
set_tests_properties(CliFramesExplicitShardBeatsTheEnvironment PROPERTIES ENVIRONMENT
  "SLURM_ARRAY_TASK_ID=1;SLURM_ARRAY_TASK_COUNT=4;SLURM_ARRAY_TASK_MIN=0")
ndrender_add_cli_test(CliFramesRejectsIndexNotBelowCount EXIT_CODE 2
  PASS "ndrender: error: --shard '3/2': the shard index I must be in 0 … N−1; expected I/N"
  ARGS frames ${_scene} -o ${_out} --shard 3/2)
ndrender_add_cli_test(CliFramesRejectsShardText EXIT_CODE 2
  PASS "ndrender: error: --shard 'a/b': expected I/N with whole numbers 0 ≤ I < N, e.g. 0/4"
  ARGS frames ${_scene} -o ${_out} --shard a/b)
ndrender_add_cli_test(CliFramesRejectsFramesOutOfRange EXIT_CODE 2
  PASS "ndrender: error: --frames '5-10': frames out of range; expected A-B, A- or A with 0 ≤ A ≤ B ≤ 9 \\(the scene has 10 frames\\)"
  ARGS frames ${_scene} -o ${_out} --frames 5-10)
ndrender_add_cli_test(CliFramesCheckNamesEveryMissingFrame EXIT_CODE 1
  PASS "^missing 2 /nonexistent/ndr-farm/frame_0002\\.png\nmissing 3 /nonexistent/ndr-farm/frame_0003\\.png\nndrender frames: 2 of 2 selected frames in /nonexistent/ndr-farm are missing or invalid\n\\[exit 1\\]"
  ARGS frames ${_scene} -o ${_out} --frames 2-3 --check)

# --check compares each frame's size with the scene's, or with --width/--height when the render
# overrode it: frames rendered at 48×32 fail the check against the scene's size and pass it with
# the same overrides.
set(_sized ${PROJECT_BINARY_DIR}/test_output/cli/frames_sized)
add_test(NAME CliFramesCheckFollowsTheSizeOverride
  COMMAND sh -c "rm -rf '${_sized}' && \"$0\" render '${PROJECT_SOURCE_DIR}/${_scene}' -o '${_sized}' --frames 0-1 --width 48 --height 32 -q && \
\"$0\" frames '${PROJECT_SOURCE_DIR}/${_scene}' -o '${_sized}' --frames 0-1 --check; echo exit=$?; \
\"$0\" frames '${PROJECT_SOURCE_DIR}/${_scene}' -o '${_sized}' --frames 0-1 --check --width 48 --height 32; echo exit=$?"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliFramesCheckFollowsTheSizeOverride PROPERTIES
  PASS_REGULAR_EXPRESSION "^invalid 0 [^\n]*frame_0000\\.png: is 48×32 pixels, expected 96×72\ninvalid 1 [^\n]*\nndrender frames: 2 of 2 selected frames [^\n]* are missing or invalid\nexit=1\n2 of 2 selected frames OK in [^\n]*\nexit=0\n$")

# `frames --check` and `render --resume` agree on what a complete frame is: a frame cut short
# (its header intact, as a full disk or a killed writer leaves it) is invalid for the one and
# redone by the other, and then passes.
set(_cut ${PROJECT_BINARY_DIR}/test_output/cli/frames_cut)
add_test(NAME CliFramesCheckAndResumeAgreeOnATruncatedFrame
  COMMAND sh -c "rm -rf '${_cut}' && \"$0\" render '${PROJECT_SOURCE_DIR}/${_scene}' -o '${_cut}' --frames 0-1 -q && \
head -c 1500 '${_cut}/frame_0001.png' > '${_cut}/cut' && mv '${_cut}/cut' '${_cut}/frame_0001.png' && \
\"$0\" frames '${PROJECT_SOURCE_DIR}/${_scene}' -o '${_cut}' --frames 0-1 --check; echo exit=$?; \
\"$0\" render '${PROJECT_SOURCE_DIR}/${_scene}' -o '${_cut}' --frames 0-1 --resume; \
\"$0\" frames '${PROJECT_SOURCE_DIR}/${_scene}' -o '${_cut}' --frames 0-1 --check; echo exit=$?"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliFramesCheckAndResumeAgreeOnATruncatedFrame PROPERTIES
  PASS_REGULAR_EXPRESSION "^invalid 1 [^\n]*frame_0001\\.png: cannot be decoded: truncated inside the IDAT chunk at byte [0-9]+ \\(the file has 1500 bytes\\)\nndrender frames: 1 of 2 selected frames [^\n]*\nexit=1\nrendered 1 frames \\(1 already done\\) into [^\n]*\n2 of 2 selected frames OK in [^\n]*\nexit=0\n$")

# The same agreement for a frame whose file is whole and whose CRCs are right but whose image data
# is damaged: the project's own PNG check finds it (encode/png_structure.h), so libpng never
# prints its own "libpng error" line (the anchored regex would fail on it: ctest joins stderr).
set(_damaged ${PROJECT_BINARY_DIR}/test_output/cli/frames_damaged)
add_test(NAME CliFramesCheckAndResumeAgreeOnDamagedData
  COMMAND sh -c "rm -rf '${_damaged}' && \"$0\" render '${PROJECT_SOURCE_DIR}/${_scene}' -o '${_damaged}' --frames 0-1 -q && \
python3 '${CMAKE_CURRENT_SOURCE_DIR}/damage_png.py' '${_damaged}/frame_0001.png' && \
\"$0\" frames '${PROJECT_SOURCE_DIR}/${_scene}' -o '${_damaged}' --frames 0-1 --check; echo exit=$?; \
\"$0\" render '${PROJECT_SOURCE_DIR}/${_scene}' -o '${_damaged}' --frames 0-1 --resume; \
\"$0\" frames '${PROJECT_SOURCE_DIR}/${_scene}' -o '${_damaged}' --frames 0-1 --check; echo exit=$?"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliFramesCheckAndResumeAgreeOnDamagedData PROPERTIES
  PASS_REGULAR_EXPRESSION "^invalid 1 [^\n]*frame_0001\\.png: cannot be decoded: the image data is corrupt[^\n]*\nndrender frames: 1 of 2 selected frames [^\n]*\nexit=1\nrendered 1 frames \\(1 already done\\) into [^\n]*\n2 of 2 selected frames OK in [^\n]*\nexit=0\n$")

# The same agreement for PNG frames of the right size that the render does not write: greyscale,
# palette, or a frame with bytes after IEND. `frames --check` names each and `render --resume`
# renders all three again; afterwards every frame is OK.
set(_kinds ${PROJECT_BINARY_DIR}/test_output/cli/frames_kinds)
add_test(NAME CliFramesCheckAndResumeAgreeOnTheKindOfPng
  COMMAND sh -c "rm -rf '${_kinds}' && \"$0\" render '${PROJECT_SOURCE_DIR}/${_scene}' -o '${_kinds}' --frames 0-3 -q && \
python3 '${CMAKE_CURRENT_SOURCE_DIR}/plant_png.py' '${_kinds}/frame_0000.png' grey && \
python3 '${CMAKE_CURRENT_SOURCE_DIR}/plant_png.py' '${_kinds}/frame_0001.png' palette && \
python3 '${CMAKE_CURRENT_SOURCE_DIR}/plant_png.py' '${_kinds}/frame_0002.png' trailing && \
\"$0\" frames '${PROJECT_SOURCE_DIR}/${_scene}' -o '${_kinds}' --frames 0-3 --check 2>&1; echo exit=$?; \
\"$0\" render '${PROJECT_SOURCE_DIR}/${_scene}' -o '${_kinds}' --frames 0-3 --resume; \
\"$0\" frames '${PROJECT_SOURCE_DIR}/${_scene}' -o '${_kinds}' --frames 0-3 --check; echo exit=$?"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliFramesCheckAndResumeAgreeOnTheKindOfPng PROPERTIES
  PASS_REGULAR_EXPRESSION "^invalid 0 [^\n]*frame_0000\\.png: is a grey PNG at 8 bits, expected RGB at 8 bits\ninvalid 1 [^\n]*frame_0001\\.png: is a palette PNG at 8 bits, expected RGB at 8 bits\ninvalid 2 [^\n]*frame_0002\\.png: cannot be decoded: 4 bytes follow its IEND chunk \\(the file has [0-9]+ bytes\\)\nndrender frames: 3 of 4 selected frames [^\n]*\nexit=1\nrendered 3 frames \\(1 already done\\) into [^\n]*\n4 of 4 selected frames OK in [^\n]*\nexit=0\n$")
