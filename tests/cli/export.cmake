# `ndrender export gltf|html|pov`: the command line as a user types it. The real-tool checks
# of what it writes are in tests/export (validator, three.js, POV-Ray cross-check).
set(_exp_out ${PROJECT_BINARY_DIR}/tests/cli/export_out)
file(MAKE_DIRECTORY ${_exp_out} ${_exp_out}/folder.glb)

ndrender_add_cli_test(CliExportGltfWrites PASS "wrote .*paper_fig1.glb: 1 objects, 60 frames as 60 keys \\(59 morph targets\\), LINEAR"
  ARGS export gltf scenes/paper_fig1.json -o ${_exp_out}/paper_fig1.glb)
ndrender_add_cli_test(CliExportGltfSampledKeys PASS "60 frames as 16 keys \\(15 morph targets\\), STEP"
  ARGS export gltf scenes/paper_fig1.json -o ${_exp_out}/paper_fig1_16.gltf --max-keys 16 --step)
ndrender_add_cli_test(CliExportGltfBadExtension EXIT_CODE 2 PASS "error: -o .*x\\.obj: the output must end in \\.glb \\(binary\\) or \\.gltf \\(JSON\\)"
  ARGS export gltf scenes/paper_fig1.json -o ${_exp_out}/x.obj)
ndrender_add_cli_test(CliExportGltfMissingFolder EXIT_CODE 3 PASS "error: .*no/such/x\\.glb: folder '.*no/such' does not exist"
  ARGS export gltf scenes/paper_fig1.json -o ${_exp_out}/no/such/x.glb)
ndrender_add_cli_test(CliExportGltfUnwritableFolder EXIT_CODE 3 PASS "error: /proc/x\\.glb: "
  ARGS export gltf scenes/paper_fig1.json -o /proc/x.glb)
ndrender_add_cli_test(CliExportGltfOutputIsAFolder EXIT_CODE 3 PASS "error: .*folder\\.glb: is a folder, expected a \\.glb or \\.gltf file"
  ARGS export gltf scenes/paper_fig1.json -o ${_exp_out}/folder.glb)
ndrender_add_cli_test(CliExportGltfTooLarge EXIT_CODE 2 PASS "too large for glTF export: 262144 vertices × 200 keyed frames need about [0-9]+ MiB of vertex data, over the 1024 MiB limit"
  ARGS export gltf tests/export/limits/gltf_too_large_18cube.json -o ${_exp_out}/big.glb --max-keys 200)
ndrender_add_cli_test(CliExportGltfTooMuchMemory EXIT_CODE 2 PASS "too large for glTF export: 16384 vertices × 10 keyed frames need about 517 MiB of vertex data, and about 32[0-9][0-9] MiB of memory to write a \\.gltf, over the 2048 MiB limit; lower --max-keys or export fewer --frames \\(a \\.glb needs half the memory\\)"
  ARGS export gltf tests/export/limits/gltf_tubes_memory_14cube.json -o ${_exp_out}/big.gltf --edges tubes)
ndrender_add_cli_test(CliExportGltfBadFrames EXIT_CODE 2 PASS "--frames"
  ARGS export gltf scenes/paper_fig1.json -o ${_exp_out}/f.glb --frames 50-70)

ndrender_add_cli_test(CliExportPovWrites PASS "wrote 2 POV-Ray frames to .*pov_fig1\n"
  ARGS export pov scenes/paper_fig1.json -o ${_exp_out}/pov_fig1 --frames 0-1)
ndrender_add_cli_test(CliExportPovRenders PASS "wrote 1 POV-Ray frames to .*pov_fig1_render and rendered them to PNG"
  ARGS export pov scenes/paper_fig1.json -o ${_exp_out}/pov_fig1_render --frames 59 --render)
ndrender_add_cli_test(CliExportPovOutputIsAFile EXIT_CODE 3 PASS "error: .*expect_exit\\.sh: is a file, expected the folder for the \\.pov frames"
  ARGS export pov scenes/paper_fig1.json -o tests/cli/expect_exit.sh)
ndrender_add_cli_test(CliExportPovTooLarge EXIT_CODE 2 PASS "too large for POV-Ray export: 589824 edges, vertices, trail dots and face corners per frame, over the limit of 500000"
  ARGS export pov tests/export/limits/pov_too_large_16cube.json -o ${_exp_out}/big_pov)
# povray missing when --render asks for it: a one-line error and exit 3, before anything is written.
add_test(NAME CliExportPovPovrayMissing
         COMMAND ${CMAKE_COMMAND} -E env NDRENDER_POVRAY=/nonexistent/povray
                 ${PROJECT_SOURCE_DIR}/tests/cli/expect_exit.sh 3 $<TARGET_FILE:ndrender>
                 export pov scenes/paper_fig1.json -o ${_exp_out}/pov_missing --render
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(CliExportPovPovrayMissing PROPERTIES PASS_REGULAR_EXPRESSION
  "^ndrender: error: --render: NDRENDER_POVRAY=/nonexistent/povray is not an executable\n\\[exit 3\\]")

# `ndrender export off`: one frame's posed and sliced geometry; the views glTF and POV-Ray refuse.
ndrender_add_cli_test(CliExportOffSection PASS "wrote .*slice_24cell\\.off: object 'section' at frame 48, [0-9]+ vertices, [0-9]+ edges, [0-9]+ faces in 4-D\n"
  ARGS export off scenes/slice_24cell.json --object section --frame 48 -o ${_exp_out}/slice_24cell.off)
ndrender_add_cli_test(CliExportOffWhole PASS "wrote .*cell24\\.off: object '24-cell' at frame 0, 24 vertices, 96 edges, 96 faces in 4-D\n"
  ARGS export off scenes/cell24.json -o ${_exp_out}/cell24.off)
ndrender_add_cli_test(CliExportOffNeedsObject EXIT_CODE 2 PASS "error: export off: the scene has 2 objects; expected --object with one of '24-cell', 'section'\n"
  ARGS export off scenes/slice_24cell.json -o ${_exp_out}/x.off)
ndrender_add_cli_test(CliExportOffUnknownObject EXIT_CODE 2 PASS "error: --object: no object is named 'cube'; expected one of '24-cell', 'section'\n"
  ARGS export off scenes/slice_24cell.json --object cube -o ${_exp_out}/x.off)
ndrender_add_cli_test(CliExportOffBeyondTheAnimation EXIT_CODE 2 PASS "error: --frame: 96 is beyond the animation; expected a frame 0 … 95\n"
  ARGS export off scenes/slice_24cell.json --object section --frame 96 -o ${_exp_out}/x.off)
ndrender_add_cli_test(CliExportGltfRefusesASlice EXIT_CODE 2 PASS "error: .*slice_24cell\\.json: object 'section' is sliced: glTF and POV-Ray exports keep"
  ARGS export gltf scenes/slice_24cell.json -o ${_exp_out}/slice.glb)
ndrender_add_cli_test(CliExportPovRefusesStereographic EXIT_CODE 2 PASS "error: .*stereographic_120cell\\.json: a stereographic camera draws edges as arcs"
  ARGS export pov scenes/stereographic_120cell.json -o ${_exp_out}/stereo_pov)
# `ndrender export html`: what the page draws is checked in a browser (tests/viewer).
file(MAKE_DIRECTORY ${_exp_out}/folder.html)
ndrender_add_cli_test(CliExportHtmlWrites PASS "wrote .*paper_fig1\\.html: 1 objects, frames 0-59, [0-9]+ bytes"
  ARGS export html scenes/paper_fig1.json -o ${_exp_out}/paper_fig1.html)
ndrender_add_cli_test(CliExportHtmlFrames PASS "wrote .*fig1_part\\.html: 1 objects, frames 10-20, "
  ARGS export html scenes/paper_fig1.json -o ${_exp_out}/fig1_part.html --frames 10-20)
ndrender_add_cli_test(CliExportHtmlBadFrames EXIT_CODE 2 PASS "error: --frames '50-70': frames out of range"
  ARGS export html scenes/paper_fig1.json -o ${_exp_out}/f.html --frames 50-70)
ndrender_add_cli_test(CliExportHtmlMissingFolder EXIT_CODE 3 PASS "error: .*no/such/x\\.html: folder '.*no/such' does not exist"
  ARGS export html scenes/paper_fig1.json -o ${_exp_out}/no/such/x.html)
ndrender_add_cli_test(CliExportHtmlOutputIsAFolder EXIT_CODE 3 PASS "error: .*folder\\.html: is a folder; expected a file name"
  ARGS export html scenes/paper_fig1.json -o ${_exp_out}/folder.html)
# The views the viewer cannot draw are refused, like glTF's.
ndrender_add_cli_test(CliExportHtmlRefusesASlice EXIT_CODE 2 PASS "error: .*slice_24cell\\.json: object 'section' is sliced, and the HTML viewer draws whole objects"
  ARGS export html scenes/slice_24cell.json -o ${_exp_out}/slice.html)
ndrender_add_cli_test(CliExportHtmlRefusesSchlegel EXIT_CODE 2 PASS "error: .*schlegel_4cube\\.json: the HTML viewer has no Schlegel camera"
  ARGS export html scenes/schlegel_4cube.json -o ${_exp_out}/schlegel.html)
