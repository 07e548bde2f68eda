# `ndrender render` as a user runs it: frames on disk, --list-frames, --resume, --gif, EXR,
# interruption, and the exit codes of core/error.h (2 bad input, 3 unwritable output, 130 when
# interrupted). Scenes are the small golden cases (160×120); every output goes under the build dir.
set(_scene ${PROJECT_SOURCE_DIR}/tests/golden/tesseract_trail/scene.json)  # 6 frames
set(_out ${PROJECT_BINARY_DIR}/test_output/cli/render)

ndrender_add_cli_test(CliRenderWritesFrames EXIT_CODE 0
  PASS "rendered 6 frames \\(0 already done\\) into [^\n]*/render/all in"
  ARGS render ${_scene} -o ${_out}/all --threads 2)
ndrender_add_cli_test(CliRenderQuietPrintsNothing EXIT_CODE 0 PASS "^\\[exit 0\\]\n$"
  ARGS render ${_scene} -o ${_out}/quiet --frames 2 -q)
ndrender_add_cli_test(CliRenderListFramesOfAShard EXIT_CODE 0
  PASS "^1 [^\n]*/list/frame_0001\\.png\n4 [^\n]*/list/frame_0004\\.png\n\\[exit 0\\]"
  ARGS render ${_scene} -o ${_out}/list --list-frames --shard 1/3)
ndrender_add_cli_test(CliRenderListFramesOfARange EXIT_CODE 0
  PASS "^3 [^\n]*frame_0003\\.png\n4 [^\n]*frame_0004\\.png\n5 [^\n]*frame_0005\\.png\n\\[exit 0\\]"
  ARGS render ${_scene} -o ${_out}/list --list-frames --frames 3-)
ndrender_add_cli_test(CliRenderExr EXIT_CODE 0 PASS "rendered 1 frames"
  ARGS render ${_scene} -o ${_out}/exr --format exr --frames 0)

# --png-compression small writes the same pixels through the small encoder (compare with --fail 0:
# bit for bit after decoding) and, on a dense frame (the 12-cube's 24 576 translucent edges at
# 640×640), a smaller file.
set(_dense ${PROJECT_SOURCE_DIR}/tests/bench/cube12_1920.json)
add_test(NAME CliRenderPngCompressionSmall
  COMMAND sh -c "rm -rf '${_out}/pngc' && \"$0\" render '${_dense}' -o '${_out}/pngc/fast' --frames 0 -q --width 640 --height 640 && \
\"$0\" render '${_dense}' -o '${_out}/pngc/small' --frames 0 -q --width 640 --height 640 \
--png-compression small && \
\"$0\" compare '${_out}/pngc/fast' '${_out}/pngc/small' --fail 0 --fail-percent 0 && \
test $(wc -c < '${_out}/pngc/small/frame_0000.png') -lt $(wc -c < '${_out}/pngc/fast/frame_0000.png') && \
echo smaller" $<TARGET_FILE:ndrender>)
set_tests_properties(CliRenderPngCompressionSmall PROPERTIES
  PASS_REGULAR_EXPRESSION "compared 1 frames[^\n]*: 0 differ [^\n]*\nsmaller\n$")
ndrender_add_cli_test(CliRenderPngCompressionChoices EXIT_CODE 2
  PASS "^ndrender: error: --png-compression[^\n]*fast[^\n]*small"
  ARGS render ${_scene} -o ${_out}/pngc_bad --png-compression best)

# --resume: a second run over a larger range renders only the frames not yet on disk, and
# --list-frames --resume lists only those.
add_test(NAME CliRenderResumeSkipsDoneFrames
  COMMAND sh -c "rm -rf '${_out}/resume' && \"$0\" render '${_scene}' -o '${_out}/resume' --frames 0-2 -q && \
\"$0\" render '${_scene}' -o '${_out}/resume' --frames 0-3 --resume --list-frames && \
\"$0\" render '${_scene}' -o '${_out}/resume' --frames 0-3 --resume" $<TARGET_FILE:ndrender>)
set_tests_properties(CliRenderResumeSkipsDoneFrames PROPERTIES
  PASS_REGULAR_EXPRESSION "^3 [^\n]*frame_0003\\.png\nrendered 1 frames \\(3 already done\\)")

# --gif assembles DIR/preview.gif from the frames on disk; with frames of the range missing (an
# unfinished shard), it refuses with exit 3 and names the first missing frame.
add_test(NAME CliRenderGifPreview
  COMMAND sh -c "rm -rf '${_out}/gif' && \"$0\" render '${_scene}' -o '${_out}/gif' --gif -q && test -s '${_out}/gif/preview.gif' && echo gif-ok"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliRenderGifPreview PROPERTIES PASS_REGULAR_EXPRESSION "^gif-ok\n$")
ndrender_add_cli_test(CliRenderGifNeedsEveryFrame EXIT_CODE 3
  PASS "ndrender: error: [^\n]*preview\\.gif: cannot assemble the GIF preview: 3 frames of the range are not rendered yet \\(the first is frame 1\\)"
  ARGS render ${_scene} -o ${_out}/gif_shard --shard 0/2 --gif -q)

# SIGINT mid-run: the frames in flight finish, no new one starts, exit 130; every file left is a
# complete frame (no temporary files), and --resume then finishes the animation.
add_test(NAME CliRenderInterruptLeavesOnlyCompleteFrames
  COMMAND sh -c "rm -rf '${_out}/int'; mkdir -p '${_out}/int'; \
\"$0\" render '${PROJECT_SOURCE_DIR}/scenes/paper_fig1.json' -o '${_out}/int' --width 1920 --height 1080 --threads 1 -q & pid=$!; \
while [ -z \"$(ls '${_out}/int' | grep '^frame_')\" ]; do sleep 0.05; done; kill -INT $pid; wait $pid; echo exit=$?; \
ls -A '${_out}/int' | grep -c '^\\.' ; \
\"$0\" render '${PROJECT_SOURCE_DIR}/scenes/paper_fig1.json' -o '${_out}/int' --width 1920 --height 1080 --resume --frames 0-59 --list-frames | wc -l | awk '{print ($1 < 60) ? \"fewer-left\" : \"none-done\"}'"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliRenderInterruptLeavesOnlyCompleteFrames PROPERTIES
  PASS_REGULAR_EXPRESSION "interrupted: [0-9]+ frames written to [^\n]*; rerun with --resume to finish\nexit=130\n0\nfewer-left\n$"
  TIMEOUT 120)

# Errors: one line and the exit code.
ndrender_add_cli_test(CliRenderUnwritableFolder EXIT_CODE 3
  PASS "ndrender: error: /dev/null/frames: cannot create the output folder"
  ARGS render ${_scene} -o /dev/null/frames)
ndrender_add_cli_test(CliRenderMissingScene EXIT_CODE 2 PASS "ndrender: error: no/such\\.json: "
  ARGS render no/such.json -o ${_out}/missing)
ndrender_add_cli_test(CliRenderTooLarge EXIT_CODE 2
  PASS "ndrender: error: --width/--height is 16384×8192 = 134 217 728 pixels \\(a 2\\.0 GiB float RGBA framebuffer\\); the limit is 67 108 864 pixels"
  ARGS render ${_scene} -o ${_out}/large --width 16384 --height 8192)
ndrender_add_cli_test(CliRenderFrameRangeOutside EXIT_CODE 2 PASS "ndrender: error: [^\n]*--frames"
  ARGS render ${_scene} -o ${_out}/range --frames 4-99)
ndrender_add_cli_test(CliRenderBadShard EXIT_CODE 2 PASS "ndrender: error: [^\n]*--shard"
  ARGS render ${_scene} -o ${_out}/shard --shard 3/3)
ndrender_add_cli_test(CliRenderBadFormat EXIT_CODE 2 PASS "--format: bmp not in \\{png,exr,svg,pdf\\}"
  ARGS render ${_scene} -o ${_out}/format --format bmp)

# The memory model (scene_limits.h) counts everything a frame costs: 1 024 trail vertices over
# 100 000 frames (a late frame draws 102 400 000 dots) are refused at once, and `check` states
# the figure; 8192² frames with --threads 8 are drawn one at a time, said in
# one line on stderr (here before an unwritable output folder stops the run, to keep it cheap).
set(_trails ${PROJECT_SOURCE_DIR}/tests/cli/data/trails_too_long.json)
ndrender_add_cli_test(CliRenderRefusesTrailsBeyondTheMemoryLimit EXIT_CODE 2
  PASS "^ndrender: error: [^\n]*trails_too_long\\.json: too large to render: one frame needs about [0-9.]+ GiB of memory \\(trail dots [0-9.]+ GiB: 102 400 000 a frame; trail paths [0-9.]+ GiB; framebuffer [^;]+; meshes [^)]+\\), over the limit of 2\\.0 GiB; use fewer trail vertices, a shorter trail \"length\" or a larger \"every\"\n\\[exit 2\\]\n$"
  ARGS render ${_trails} --frames 99999 -q --threads 1 -o ${_out}/trails)
math(EXPR _hang "20 * ${NDRENDER_HANG_TIMEOUT_FACTOR}")
set_tests_properties(CliRenderRefusesTrailsBeyondTheMemoryLimit PROPERTIES TIMEOUT ${_hang})
ndrender_add_cli_test(CliCheckStatesTheTrailCost EXIT_CODE 0
  PASS "102 400 000 trail dots, about [0-9.]+ GiB of memory to render one frame at a time \\([0-9.]+ GiB more for each further frame in flight\\)"
  ARGS check ${_trails})
ndrender_add_cli_test(CliRenderDrawsLargeFramesOneAtATime EXIT_CODE 3
  PASS "^ndrender: note: drawing 1 frame at a time instead of 8, each on 8 threads: a frame needs about 1\\.0 GiB, and the memory limit is 2\\.0 GiB\nndrender: error: /dev/null/frames: cannot create the output folder"
  ARGS render scenes/paper_fig1.json --width 8192 --height 8192 --threads 8 --frames 0-7 -o /dev/null/frames)
ndrender_add_cli_test(CliRenderKeepsThreadsThatFit EXIT_CODE 3
  PASS "^ndrender: error: /dev/null/frames: cannot create the output folder"
  ARGS render scenes/paper_fig1.json --width 4096 --height 4095 --threads 8 --frames 0-7 -o /dev/null/frames)
