# `ndrender render --frame N -o FILE.png|.exr|.tif`: one frame as one named file (the -o rule of
# output/still_file.h), with its DPI recorded, and --pixel-scale (scene/pixel_scale.h; the
# picture itself is checked in tests/scene/pixel_scale_test.cpp).
set(_scene ${PROJECT_SOURCE_DIR}/tests/golden/tesseract_trail/scene.json)  # 6 frames, 160×120
set(_out ${PROJECT_BINARY_DIR}/test_output/cli/still)

# One frame and an image extension: a file, 300 dpi by default (PNG stores 11811 pixels a metre,
# which reads back as 299.999).
add_test(NAME CliStillPngIsOneFile
  COMMAND sh -c "rm -rf '${_out}/png'; \"$0\" render '${_scene}' --frame 3 -o '${_out}/png/figure.png' && test -f '${_out}/png/figure.png' && ls '${_out}/png' && iinfo -v '${_out}/png/figure.png' | grep -E 'XResolution|ResolutionUnit'"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliStillPngIsOneFile PROPERTIES PASS_REGULAR_EXPRESSION
  "^wrote [^\n]*/png/figure\\.png \\(frame 3, 160×120, 300 dpi\\) in [0-9.]+ s\nfigure\\.png\n *ResolutionUnit: \"inch\"\n *XResolution: 299\\.99[0-9]*\n$")
# TIFF with --dpi and --pixel-scale: 2× the size, the DPI as given.
add_test(NAME CliStillTiffWithDpiAndPixelScale
  COMMAND sh -c "rm -rf '${_out}/tif'; \"$0\" render '${_scene}' --frame 0 -o '${_out}/tif/figure.tif' --dpi 600 --pixel-scale 2 -q && iinfo -v '${_out}/tif/figure.tif' | grep -E ' x |XResolution'"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliStillTiffWithDpiAndPixelScale PROPERTIES PASS_REGULAR_EXPRESSION
  "figure\\.tif : +320 x +240, 3 channel, uint8 tiff\n *XResolution: 600\n$")
ndrender_add_cli_test(CliStillExr EXIT_CODE 0
  PASS "^wrote [^\n]*/figure\\.exr \\(frame 5, 160×120\\) in [0-9.]+ s\n\\[exit 0\\]"
  ARGS render ${_scene} --frames 5 -o ${_out}/exr/figure.exr)
# More than one frame: -o is a folder, whatever its name.
add_test(NAME CliStillTwoFramesMakeAFolder
  COMMAND sh -c "rm -rf '${_out}/two.png'; \"$0\" render '${_scene}' --frames 1-2 -o '${_out}/two.png' -q && ls '${_out}/two.png'"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliStillTwoFramesMakeAFolder PROPERTIES PASS_REGULAR_EXPRESSION
  "^frame_0001\\.png\nframe_0002\\.png\nndrender\\.json\n$")
ndrender_add_cli_test(CliStillListsItsFile EXIT_CODE 0 PASS "^4 [^\n]*/list/f\\.png\n\\[exit 0\\]"
  ARGS render ${_scene} --frame 4 -o ${_out}/list/f.png --list-frames)
ndrender_add_one_line_test(CliStillFrameIsOneNumber EXIT_CODE 2
  PASS "^ndrender: error: --frame is 1-3; expected one frame number \\(--frames takes a range\\)\n$"
  ARGS render ${_scene} --frame 1-3 -o ${_out}/bad.png)
ndrender_add_one_line_test(CliStillNotWithVideo EXIT_CODE 2
  PASS "^ndrender: error: -o [^\n]*/v\\.png is one still; --video and --gif need a folder of frames \\(-o DIR\\) or none\n$"
  ARGS render ${_scene} --frame 1 -o ${_out}/v.png --video ${_out}/v.mp4)
ndrender_add_one_line_test(CliPixelScaleTooLarge EXIT_CODE 2
  PASS "^ndrender: error: --pixel-scale is 10240×7680 = 78 643 200 pixels "
  ARGS render ${_scene} --frame 1 -o ${_out}/big.png --pixel-scale 64)

# Nonsense refused with the range before any work: a resolution that a PNG's pHYs would hold as
# 0 pixels a metre, and a pixel scale that would leave an empty 1×1 image.
ndrender_add_one_line_test(CliStillDpiTooSmall EXIT_CODE 2
  PASS "^ndrender: error: --dpi is 0\\.001. expected a finite number in \\[1, 1e\\+06\\]\n\\[exit 2\\]\n$"
  ARGS render ${_scene} --frame 1 -o ${_out}/dpi.png --dpi 0.001)
ndrender_add_one_line_test(CliPixelScaleTooSmall EXIT_CODE 2
  PASS "^ndrender: error: --pixel-scale is 1e-300. expected a finite number in \\[0\\.015625, 64\\]\n\\[exit 2\\]\n$"
  ARGS render ${_scene} --frame 1 -o ${_out}/tiny.png --pixel-scale 1e-300)
# An image extension ndrender does not write, for one frame: a mistake, named with the formats it
# writes, and nothing made (not a folder x.jpg/). An extension that is no image format's keeps the
# documented rule (a folder).
add_test(NAME CliStillUnsupportedImageExtension
  COMMAND sh -c "rm -rf '${_out}/x.jpg' '${_out}/y.GIF' '${_out}/frames.d'; \
'${PROJECT_SOURCE_DIR}/tests/cli/expect_one_line.sh' 2 \"$0\" render '${_scene}' --frame 5 -o '${_out}/x.jpg'; \
'${PROJECT_SOURCE_DIR}/tests/cli/expect_one_line.sh' 2 \"$0\" render '${_scene}' --frame 5 -o '${_out}/y.GIF'; \
test -e '${_out}/x.jpg' || test -e '${_out}/y.GIF' || echo nothing-made; \
\"$0\" render '${_scene}' --frame 5 -o '${_out}/frames.d' -q && ls '${_out}/frames.d' | head -1"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliStillUnsupportedImageExtension PROPERTIES PASS_REGULAR_EXPRESSION
  "^ndrender: error: -o [^\n]*/x\\.jpg: \\.jpg is not a format ndrender writes. expected a still named \\.png, \\.exr, \\.tif, \\.tiff, \\.svg or \\.pdf, or -o DIR for a folder of frames\n\\[exit 2\\]\nndrender: error: -o [^\n]*/y\\.GIF: \\.gif is not a format ndrender writes. [^\n]* \\(a GIF animation is --video NAME\\.gif\\)\n\\[exit 2\\]\nnothing-made\nframe_0005\\.png\n$")
# The geometric views as vector stills: a stereographic camera's arcs as many short SVG paths, a
# slice's section in a PDF.
add_test(NAME CliStillStereographicSvg
  COMMAND sh -c "rm -rf '${_out}/stereo'; \"$0\" render '${PROJECT_SOURCE_DIR}/tests/golden/stereographic_120cell/scene.json' --frame 1 -o '${_out}/stereo/arcs.svg' && grep -c '<path' '${_out}/stereo/arcs.svg'"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliStillStereographicSvg PROPERTIES PASS_REGULAR_EXPRESSION
  "^wrote [^\n]*/stereo/arcs\\.svg \\(frame 1, 240×180 px\\)\n[0-9][0-9][0-9]+\n$")
add_test(NAME CliStillSlicePdf
  COMMAND sh -c "rm -rf '${_out}/slice'; \"$0\" render '${PROJECT_SOURCE_DIR}/tests/golden/slice_24cell/scene.json' --frame 1 -o '${_out}/slice/section.pdf' && test -s '${_out}/slice/section.pdf'"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliStillSlicePdf PROPERTIES PASS_REGULAR_EXPRESSION
  "^wrote [^\n]*/slice/section\\.pdf \\(frame 1, 200×150 px\\)\n$")
