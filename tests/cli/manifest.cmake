# The output folder holds one render (output/render_manifest.h): DIR/ndrender.json describes it,
# --resume refuses another scene, size or format (exit 2), frames outside the animation are
# warned about and fail `frames --check`, and `render --clean` removes only that render's files.
set(_scene ${PROJECT_SOURCE_DIR}/tests/golden/tesseract_trail/scene.json)  # 6 frames, 160×120
set(_long ${PROJECT_SOURCE_DIR}/scenes/paper_fig1.json)                     # 60 frames
set(_out ${PROJECT_BINARY_DIR}/test_output/cli/manifest)

add_test(NAME CliManifestWritten
  COMMAND sh -c "rm -rf '${_out}/m'; \"$0\" render '${_scene}' -o '${_out}/m' -q --shard 1/2 && cat '${_out}/m/ndrender.json'"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliManifestWritten PROPERTIES PASS_REGULAR_EXPRESSION
  "\"ndrender\": \"[0-9.]+\",\n  \"scene\": \"fnv1a64:[0-9a-f]+\",\n  \"frames\": {\n    \"first\": 0,\n    \"last\": 5,\n    \"count\": 6\n  },\n  \"width\": 160,\n  \"height\": 120,\n  \"format\": \"png\",\n  \"bits\": 8,\n  \"pixel_scale\": 1\\.0,\n  \"dpi\": 0\\.0\n}")

# A 60-frame render, then the 6-frame scene resumed into the same folder: refused, naming what
# changed; rendered afresh without --resume: 54 stale frames are warned about and `frames --check`
# lists them and exits 1; a `render --clean` after that removes only what the manifest now records
# (the 6-frame render's files), so the 54 stay and are warned about again.
add_test(NAME CliManifestRefusesAnotherRender
  COMMAND sh -c "rm -rf '${_out}/r'; \"$0\" render '${_long}' --width 80 --height 60 -o '${_out}/r' -q && \
\"$0\" render '${_scene}' --width 80 --height 60 -o '${_out}/r' --resume; echo exit=$?"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliManifestRefusesAnotherRender PROPERTIES PASS_REGULAR_EXPRESSION
  "^ndrender: error: [^\n]*/r/ndrender\\.json: --resume: this folder holds another render: the scene \\(or a file it reads\\), the frame count changed; expected the same scene, size and format \\(rerun with --clean instead of --resume to start over\\)\nexit=2\n$")
add_test(NAME CliManifestRefusesAnotherSize
  COMMAND sh -c "rm -rf '${_out}/s'; \"$0\" render '${_scene}' -o '${_out}/s' -q --frames 0-1 && \
\"$0\" render '${_scene}' --width 80 --height 60 -o '${_out}/s' --resume; echo exit=$?"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliManifestRefusesAnotherSize PROPERTIES PASS_REGULAR_EXPRESSION
  "this folder holds another render: the image size \\(160×120 → 80×60\\) changed;[^\n]*\nexit=2\n$")
add_test(NAME CliManifestStaleFramesAndClean
  COMMAND sh -c "rm -rf '${_out}/c'; \"$0\" render '${_long}' --width 80 --height 60 -o '${_out}/c' -q && echo mine > '${_out}/c/notes.txt' && \
\"$0\" render '${_scene}' --width 80 --height 60 -o '${_out}/c' -q; \
\"$0\" frames '${_scene}' --width 80 --height 60 -o '${_out}/c' --check | tail -1; echo check=$?; \
\"$0\" frames '${_scene}' --width 80 --height 60 -o '${_out}/c' --check >/dev/null 2>&1; echo check-exit=$?; \
\"$0\" render '${_scene}' --width 80 --height 60 -o '${_out}/c' --clean -q 2>&1; ls '${_out}/c' | wc -l"
          $<TARGET_FILE:ndrender>)
# (The regex holds no ';': ctest would split it into several, any of which passes.)
set_tests_properties(CliManifestStaleFramesAndClean PROPERTIES PASS_REGULAR_EXPRESSION
  "^ndrender: warning: [^\n]*/c holds 54 frame files outside this animation's frames 0-5 \\(the first is frame_0006\\.png\\), which this render's manifest does not record, so render --clean keeps them: remove them, or use another folder\n(ndrender frames: 54 frame files [^\n]*\n)?outside [^\n]*/c/frame_0059\\.png\n(ndrender frames: [^\n]*\n)?check=0\ncheck-exit=1\nndrender: warning: [^\n]*/c holds 54 frame files outside [^\n]*\n62\n$")

# render --clean before a render removes the earlier render the manifest records (its 60 frames
# and the manifest), and nothing else (the user's notes.txt stays).
add_test(NAME CliManifestCleanRemovesTheEarlierRender
  COMMAND sh -c "rm -rf '${_out}/e'; \"$0\" render '${_long}' --width 80 --height 60 -o '${_out}/e' -q && echo mine > '${_out}/e/notes.txt' && \
\"$0\" render '${_scene}' --width 80 --height 60 -o '${_out}/e' --clean && ls '${_out}/e' | tr '\\n' ' ' && echo"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliManifestCleanRemovesTheEarlierRender PROPERTIES PASS_REGULAR_EXPRESSION
  "^removed 61 files of an earlier render from [^\n]*\nrendered 6 frames \\(0 already done\\) into [^\n]* in [0-9.]+ s\nframe_0000\\.png frame_0001\\.png frame_0002\\.png frame_0003\\.png frame_0004\\.png frame_0005\\.png ndrender\\.json notes\\.txt \n$")

# --resume needs proof: in a folder without a manifest, frames of another scene (the 10-frame
# farm scene's 0-5, of the same 96×72 size) are not trusted: every frame is rendered again, with
# one warning, and `frames --check` then passes because they are this render's.
add_test(NAME CliManifestResumeWithoutAManifestRendersAgain
  COMMAND sh -c "rm -rf '${_out}/nm'; \"$0\" render '${PROJECT_SOURCE_DIR}/tests/farm/tiny_animation.json' -o '${_out}/nm' --frames 0-5 -q && rm '${_out}/nm/ndrender.json' && \
\"$0\" render '${_scene}' --width 96 --height 72 -o '${_out}/nm' --resume 2>&1; \
\"$0\" frames '${_scene}' --width 96 --height 72 -o '${_out}/nm' --check"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliManifestResumeWithoutAManifestRendersAgain PROPERTIES PASS_REGULAR_EXPRESSION
  "^ndrender: warning: --resume: [^\n]*/nm has no manifest \\(ndrender\\.json\\) to prove its 6 frame files are this render's, so every frame is rendered again\nrendered 6 frames \\(0 already done\\) into [^\n]*\n6 of 6 selected frames OK in [^\n]*\n$")

# --clean is scoped: with --shard 1/2 it removes only shard 1's frames (1, 3, 5), so shard 0's
# stay; in a folder without a manifest it removes only temporaries and says so, keeping any
# frame_NNNN file (here one that is not even a frame).
add_test(NAME CliManifestCleanOfAShardKeepsTheOtherShard
  COMMAND sh -c "rm -rf '${_out}/sh'; \"$0\" render '${_scene}' -o '${_out}/sh' --shard 0/2 -q && \"$0\" render '${_scene}' -o '${_out}/sh' --shard 1/2 -q && \
\"$0\" render '${_scene}' -o '${_out}/sh' --shard 1/2 --clean && ls '${_out}/sh' | tr '\\n' ' ' && echo"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliManifestCleanOfAShardKeepsTheOtherShard PROPERTIES PASS_REGULAR_EXPRESSION
  "^removed 3 files of an earlier render from [^\n]*\nrendered 3 frames \\(0 already done\\) into [^\n]*\nframe_0000\\.png frame_0001\\.png frame_0002\\.png frame_0003\\.png frame_0004\\.png frame_0005\\.png ndrender\\.json \n$")
add_test(NAME CliManifestCleanWithoutAManifestKeepsFrames
  COMMAND sh -c "rm -rf '${_out}/nc'; mkdir -p '${_out}/nc' && echo mine > '${_out}/nc/frame_0009.png' && : > '${_out}/nc/.frame_0001.a1B2c3.tmp.png' && \
\"$0\" render '${_scene}' -o '${_out}/nc' --clean 2>'${_out}/nc.err'; cat '${_out}/nc.err'; ls -A '${_out}/nc' | tr '\\n' ' ' && echo && cat '${_out}/nc/frame_0009.png'"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliManifestCleanWithoutAManifestKeepsFrames PROPERTIES PASS_REGULAR_EXPRESSION
  "^removed 1 files of an earlier render from [^\n]*\nrendered 6 frames \\(0 already done\\) into [^\n]*\nndrender: warning: --clean: [^\n]*/nc has no manifest \\(ndrender\\.json\\) to say which frame files are a render's own, so it removed only temporaries and kept its 1 frame files\nndrender: warning: [^\n]*/nc holds 1 frame files outside [^\n]*\nframe_0000\\.png frame_0001\\.png frame_0002\\.png frame_0003\\.png frame_0004\\.png frame_0005\\.png frame_0009\\.png ndrender\\.json \nmine\n$")
