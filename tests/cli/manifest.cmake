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
  "\"ndrender\": \"[0-9.]+\",\n  \"scene\": \"fnv1a64:[0-9a-f]+\",\n  \"frames\": {\n    \"first\": 0,\n    \"last\": 5,\n    \"count\": 6\n  },\n  \"width\": 160,\n  \"height\": 120,\n  \"format\": \"png\",\n  \"bits\": 8\n}")

# A 60-frame render, then the 6-frame scene resumed into the same folder: refused, naming what
# changed; rendered afresh without --resume: 54 stale frames are warned about and `frames --check`
# lists them and exits 1; `render --clean` then removes those and keeps a file of the user's.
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
\"$0\" render '${_scene}' --width 80 --height 60 -o '${_out}/c' --clean && ls '${_out}/c' | tr '\\n' ' '"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliManifestStaleFramesAndClean PROPERTIES PASS_REGULAR_EXPRESSION
  "^ndrender: warning: [^\n]*/c holds 54 frame files outside this animation's frames 0-5 \\(the first is frame_0006\\.png\\); render --clean removes them, or use another folder\n(ndrender frames: 54 frame files [^\n]*\n)?outside [^\n]*/c/frame_0059\\.png\n(ndrender frames: [^\n]*\n)?check=0\ncheck-exit=1\nremoved 61 files of an earlier render from [^\n]*\nrendered 6 frames \\(0 already done\\) into [^\n]* in [0-9.]+ s\nframe_0000\\.png frame_0001\\.png frame_0002\\.png frame_0003\\.png frame_0004\\.png frame_0005\\.png ndrender\\.json notes\\.txt $")
