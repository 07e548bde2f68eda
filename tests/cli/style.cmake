# The style views (scenes/README.md, Hidden lines and culling, Dashes, Lit faces): the warnings
# for keys with nothing to act on, and dashes in every output: an SVG still writes each dashed
# edge as a dash array scaled by --pixel-scale, a PDF still and a video render.
set(_out ${PROJECT_BINARY_DIR}/test_output/cli/style)
set(_data ${PROJECT_SOURCE_DIR}/tests/cli/data/style)

ndrender_add_cli_test(CliStyleHiddenWithoutFacesWarns EXIT_CODE 0
  PASS "^ndrender: warning: [^\n]*hidden_no_faces\\.json:3:[0-9]+: /objects/0/style/hidden: no object draws faces, so \"hidden\" hides nothing; expected an object with face_opacity > 0 in front of the edges\nScene"
  ARGS check ${_data}/hidden_no_faces.json)
ndrender_add_cli_test(CliStyleShadingWithoutFacesWarns EXIT_CODE 0
  PASS "^ndrender: warning: [^\n]*shading_no_faces\\.json:3:[0-9]+: /objects/0/style/face_shading: object 'cube' draws no faces, so face_shading lights nothing; expected face_opacity > 0 or a cell key\nScene"
  ARGS check ${_data}/shading_no_faces.json)

# tests/golden/dash_24cell: "edge_dash": [6, 4] on every edge; hidden_5cube: "hidden_dash":
# [4, 3] on the hidden ones only, solid edges beside them.
set(_dash ${PROJECT_SOURCE_DIR}/tests/golden/dash_24cell/scene.json)
set(_hidden ${PROJECT_SOURCE_DIR}/tests/golden/hidden_5cube/scene.json)
add_test(NAME CliStyleEdgeDashInSvgScalesWithPixelScale
  COMMAND sh -c "rm -rf '${_out}/svg'; \"$0\" render '${_dash}' --frame 0 -o '${_out}/svg/a.svg' -q && \"$0\" render '${_dash}' --frame 0 --pixel-scale 2 -o '${_out}/svg/b.svg' -q && grep -o 'stroke-dasharray:[0-9,]*' '${_out}/svg/a.svg' | sort | uniq -c && grep -o 'stroke-dasharray:[0-9,]*' '${_out}/svg/b.svg' | sort | uniq -c"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliStyleEdgeDashInSvgScalesWithPixelScale PROPERTIES PASS_REGULAR_EXPRESSION
  "^ *[0-9]+ stroke-dasharray:6,4\n *[0-9]+ stroke-dasharray:12,8\n$")
add_test(NAME CliStyleHiddenDashInSvg
  COMMAND sh -c "rm -rf '${_out}/hidden'; \"$0\" render '${_hidden}' --frame 0 -o '${_out}/hidden/h.svg' -q && grep -c 'stroke-dasharray:4,3' '${_out}/hidden/h.svg' && grep -c 'stroke:rgb' '${_out}/hidden/h.svg'"
          $<TARGET_FILE:ndrender>)
set_tests_properties(CliStyleHiddenDashInSvg PROPERTIES PASS_REGULAR_EXPRESSION "^[1-9][0-9]*\n[1-9][0-9]*\n$")
ndrender_add_cli_test(CliStyleLitCulledPdf EXIT_CODE 0
  PASS "^wrote [^\n]*/lit\\.pdf \\(frame 1, 160×120 px\\)\n\\[exit 0\\]"
  ARGS render ${PROJECT_SOURCE_DIR}/tests/golden/lit_cell120/scene.json --frame 1 -o ${_out}/pdf/lit.pdf)
ndrender_add_cli_test(CliStyleDashedHiddenVideo EXIT_CODE 0
  PASS "wrote [^\n]*/hidden\\.mp4 \\(2 frames\\) in [0-9.]+ s\n\\[exit 0\\]"
  ARGS render ${_hidden} --video ${_out}/video/hidden.mp4)
