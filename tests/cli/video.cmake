# `ndrender render --video`: its errors as a user meets them (the media themselves are checked in
# tests/encode/video_media_test.py and gif_quality_test.py).
set(_scene ${PROJECT_SOURCE_DIR}/tests/golden/tesseract_trail/scene.json)  # 6 frames, 160×120
set(_out ${PROJECT_BINARY_DIR}/test_output/cli/video)

# A missing ffmpeg: exit 3 before any work (no output folder, no frames), naming the package.
add_test(NAME CliVideoWithoutFfmpeg
  COMMAND sh -c "rm -rf '${_out}/noff'; NDRENDER_FFMPEG= PATH=/nonexistent \"$0\" render '${_scene}' -o '${_out}/noff/frames' --video '${_out}/noff/v.mp4'; echo exit=$?; test -e '${_out}/noff' && echo created || echo nothing-created"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliVideoWithoutFfmpeg PROPERTIES PASS_REGULAR_EXPRESSION
  "^ndrender: error: --video: ffmpeg not found on PATH \\(Debian: apt-get install -y --no-install-recommends ffmpeg; or set NDRENDER_FFMPEG\\)\nexit=3\nnothing-created\n$")

# ffmpeg failing: exit 3 with its first error line (not "Conversion failed!" or "Broken pipe"),
# and neither the video nor its temporary is left.
add_test(NAME CliVideoFfmpegFails
  COMMAND sh -c "rm -rf '${_out}/fail'; mkdir -p '${_out}/fail'; NDRENDER_FFMPEG='${PROJECT_SOURCE_DIR}/tests/cli/data/failing_ffmpeg.sh' \"$0\" render '${_scene}' --video '${_out}/fail/v.mp4' -q; echo exit=$?; ls -A '${_out}/fail' | wc -l"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliVideoFfmpegFails PROPERTIES PASS_REGULAR_EXPRESSION
  "^ndrender: error: [^\n]*/fail/v\\.mp4: ffmpeg failed[^\n]*: \\[libx264 @ 0x55\\] width not divisible by 2 \\(161x121\\)\nexit=3\n0\n$")

ndrender_add_one_line_test(CliVideoUnknownExtension EXIT_CODE 2
  PASS "^ndrender: error: --video: [^\n]*clip\\.avi has no video extension; expected a name ending in \\.mp4, \\.webm, \\.mov or \\.gif\n$"
  ARGS render ${_scene} --video ${_out}/clip.avi)
ndrender_add_one_line_test(CliVideoQualityOutOfRange EXIT_CODE 2
  PASS "^ndrender: error: --quality is 60; expected a CRF from 0 to 51 for \\.mp4\n$"
  ARGS render ${_scene} --video ${_out}/q.mp4 --quality 60)
ndrender_add_one_line_test(CliVideoOfOneShard EXIT_CODE 2
  PASS "^ndrender: error: --video with shard 1/2: a shard renders part of the animation only; render the shards' frames with -o DIR, then make the video with --resume --video\n$"
  ARGS render ${_scene} --video ${_out}/s.mp4 --shard 1/2)

# --video alone writes the video and no frame files; with -o, both in one pass.
add_test(NAME CliVideoAloneWritesNoFrames
  COMMAND sh -c "rm -rf '${_out}/alone'; mkdir -p '${_out}/alone'; \"$0\" render '${_scene}' --video '${_out}/alone/v.webm' --preset fast && ls -A '${_out}/alone'"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliVideoAloneWritesNoFrames PROPERTIES PASS_REGULAR_EXPRESSION
  "^wrote [^\n]*/alone/v\\.webm \\(6 frames\\) in [0-9.]+ s\nv\\.webm\n$")
add_test(NAME CliVideoWithFrames
  COMMAND sh -c "rm -rf '${_out}/both'; \"$0\" render '${_scene}' -o '${_out}/both' --video '${_out}/both.mp4' && ls '${_out}/both' | grep -c '^frame_.*\\.png$'"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliVideoWithFrames PROPERTIES PASS_REGULAR_EXPRESSION
  "^wrote [^\n]*/both\\.mp4 \\(6 frames, also as frames in [^\n]*/both\\) in [0-9.]+ s\n6\n$")

# Every GIF option is checked before any work (exit 2, one line), not by ffmpeg after the render.
ndrender_add_one_line_test(CliVideoGifLoopsOutOfRange EXIT_CODE 2
  PASS "^ndrender: error: --gif-loops is 2147483647. expected an integer from 0 to 65536\n\\[exit 2\\]\n$"
  ARGS render ${_scene} --video ${_out}/loops.gif --gif-loops 2147483647)
ndrender_add_one_line_test(CliVideoGifWidthLeavesNoHeight EXIT_CODE 2
  PASS "^ndrender: error: --gif-width 1 makes the 160×120 frames 1×0 \\(the height in ratio, even\\). expected a width that gives a height of 2 to 16384\n\\[exit 2\\]\n$"
  ARGS render ${_scene} --video ${_out}/narrow.gif --gif-width 1)
ndrender_add_one_line_test(CliVideoGifWidthTooLarge EXIT_CODE 2
  PASS "^ndrender: error: --gif-width is 16385. expected an integer from 1 to 16384\n\\[exit 2\\]\n$"
  ARGS render ${_scene} --video ${_out}/wide.gif --gif-width 16385)

# A GIF above 50 fps (its delays are whole 1/100 s, and players slow delays under 2/100 s to
# 1/10 s): every 2nd frame of a 60 fps animation, at 30 fps, so it runs at the animation's speed
# (12 frames at 60 fps: 6 images of 3 or 4 hundredths, 0.2 s in all, give or take the last's).
add_test(NAME CliVideoGifAbove50FpsKeepsEveryKthFrame
  COMMAND sh -c "rm -f '${_out}/60fps.gif'; \"$0\" render '${CMAKE_CURRENT_SOURCE_DIR}/data/video/tesseract_60fps.json' --video '${_out}/60fps.gif' && python3 '${CMAKE_CURRENT_SOURCE_DIR}/gif_timing.py' '${_out}/60fps.gif'"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliVideoGifAbove50FpsKeepsEveryKthFrame PROPERTIES PASS_REGULAR_EXPRESSION
  "^ndrender: note: --video \\.gif: 60 fps is above a GIF's 50 \\(its frame delays are whole 1/100 s, and players show delays under 2/100 s at 1/10 s\\). it keeps every 2nd frame and plays at 30 fps\nwrote [^\n]*/60fps\\.gif \\(12 frames\\) in [0-9.]+ s\n6 images, delays \\[3, 4\\], (20|21) cs\n$")

# The same rule for the GIF preview (render --gif, Python's to_gif and show): the library's own GIF
# writer keeps every 2nd frame of the 60 fps animation and plays at 30 fps (delays of 3/100 s, the
# writer's 100/fps rounded down), where it wrote 12 images of 1/100 s that players slow to 1/10 s.
add_test(NAME CliRenderGifPreviewAbove50FpsKeepsEveryKthFrame
  COMMAND sh -c "rm -rf '${_out}/60fps_preview'; \"$0\" render '${CMAKE_CURRENT_SOURCE_DIR}/data/video/tesseract_60fps.json' -o '${_out}/60fps_preview' --gif >/dev/null && python3 '${CMAKE_CURRENT_SOURCE_DIR}/gif_timing.py' '${_out}/60fps_preview/preview.gif'"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliRenderGifPreviewAbove50FpsKeepsEveryKthFrame PROPERTIES PASS_REGULAR_EXPRESSION
  "^ndrender: note: --gif: 60 fps is above a GIF's 50 \\(its frame delays are whole 1/100 s, and players show delays under 2/100 s at 1/10 s\\). it keeps every 2nd frame and plays at 30 fps\n6 images, delays \\[3\\], 18 cs\n$")
