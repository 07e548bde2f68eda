# Motion keys: the warning for absolute "rotations" keys that the geodesic cannot
# honour, from check and render, and none for a valid half-turn or a relative "turn" key.

ndrender_add_cli_test(CliCheckWarnsAboutAFullTurnKeyedAsAPose EXIT_CODE 0
  PASS "ndrender: warning: tests/cli/data/motion/five_cube_360_rotations\\.json:7:[0-9]+: /objects/0/keys/1/rotations: the angle in plane \\[0, 4\\] changes by 360° from the previous key \\(frame 0\\), but between two poses the geodesic turns each plane by at most 180°, so the object does not turn that way. to turn by these angles, write \"turn\": \\[\\[0, 4, 360\\], \\[1, 3, 360\\]\\] instead of \"rotations\" in this key\nScene"
  ARGS check tests/cli/data/motion/five_cube_360_rotations.json)
ndrender_add_cli_test(CliRenderWarnsAboutAFullTurnKeyedAsAPose EXIT_CODE 0
  PASS "ndrender: warning: [^\n]*five_cube_360_rotations\\.json:7:[0-9]+: /objects/0/keys/1/rotations: the angle in plane \\[0, 4\\] changes by 360°[^\n]*write \"turn\": \\[\\[0, 4, 360\\], \\[1, 3, 360\\]\\]"
  ARGS render tests/cli/data/motion/five_cube_360_rotations.json --frames 0 -q --width 32 --height 24
       -o ${CMAKE_CURRENT_BINARY_DIR}/motion_warning_render)
ndrender_add_cli_test(CliCheckWarnsAboutEqualPosesWithOtherAngles EXIT_CODE 0
  PASS "ndrender: warning: [^\n]*equal_poses_rotations\\.json:7:[0-9]+: /objects/0/keys/1/rotations: the pose equals the previous key.s \\(frame 0\\) while its angles differ, so the object does not move between them. to turn by these angles, write \"turn\": \\[\\[0, 1, -180\\], \\[0, 2, 180\\], \\[1, 2, -180\\]\\]"
  ARGS check tests/cli/data/motion/equal_poses_rotations.json)
# A half-turn of exactly 180° is valid: the summary and no warning.
ndrender_add_cli_test(CliCheckAcceptsAHalfTurnWithoutWarning EXIT_CODE 0
  PASS "^Scene \"half_turn_rotations\""
  ARGS check tests/cli/data/motion/half_turn_rotations.json)
ndrender_add_cli_test(CliCheckAcceptsRelativeTurnsWithoutWarning EXIT_CODE 0
  PASS "^Scene \"spin_5cube\""
  ARGS check scenes/spin_5cube.json)

# Camera sanity: one rule (projection/eye_clearance.h). check and render warn with the frame range;
# export gltf refuses with the same sentence.
ndrender_add_cli_test(CliCheckWarnsAboutAnEyeInsideTheObject EXIT_CODE 0
  PASS "ndrender: warning: tests/golden/clip_behind_eye/scene\\.json: object 'hypercube' has vertices behind an eye of the camera at frames 0–2: the eye is inside the object there"
  ARGS check tests/golden/clip_behind_eye/scene.json)
ndrender_add_cli_test(CliRenderWarnsAboutAnEyeInsideTheObject EXIT_CODE 0
  PASS "ndrender: warning: [^\n]*object 'hypercube' has vertices behind an eye of the camera at frames 0–2"
  ARGS render tests/golden/clip_behind_eye/scene.json --frames 0 -q -o ${CMAKE_CURRENT_BINARY_DIR}/motion_eye_render)
ndrender_add_cli_test(CliExportGltfRefusesAnEyeInsideTheObjectByTheSameRule EXIT_CODE 2
  PASS "ndrender: error: tests/golden/clip_behind_eye/scene\\.json: glTF export: object 'hypercube' has vertices behind an eye of the camera at frames 0–2: the eye is inside"
  ARGS export gltf tests/golden/clip_behind_eye/scene.json -o ${CMAKE_CURRENT_BINARY_DIR}/motion_eye.glb)
ndrender_add_cli_test(CliCheckDoesNotWarnAboutADistantEye EXIT_CODE 0
  PASS "^Scene \"paper_fig1\""
  ARGS check scenes/paper_fig1.json)

# The issue's "done when": the 360° scene spins (frames 0 and 30 differ, so the comparison can fail), and its frame at a
# quarter turn is the picture of a scene keyed at 90° (compare with the default tolerances).
set(_motion_out ${PROJECT_BINARY_DIR}/test_output/cli/motion)
set(_motion_data ${PROJECT_SOURCE_DIR}/tests/cli/data/motion)
add_test(NAME CliQuarterOfAFullTurnIsTheNinetyDegreePicture
  COMMAND sh -c "rm -rf '${_motion_out}/q' '${_motion_out}/n' && \
\"$0\" render '${_motion_data}/quarter_of_360.json' -o '${_motion_out}/q' --frames 30 -q && \
\"$0\" render '${_motion_data}/ninety_degrees.json' -o '${_motion_out}/n' --frames 30 -q && \
\"$0\" compare '${_motion_out}/n' '${_motion_out}/q' --diff-dir '${_motion_out}/qn_diff'; echo exit=$?" $<TARGET_FILE:ndrender>)
set_tests_properties(CliQuarterOfAFullTurnIsTheNinetyDegreePicture PROPERTIES
  PASS_REGULAR_EXPRESSION "compared 1 frames? [^\n]*: 0 differ[^\n]*\nexit=0\n$")
add_test(NAME CliFullTurnFramesDiffer
  COMMAND sh -c "rm -rf '${_motion_out}/a' '${_motion_out}/b' && \
\"$0\" render '${_motion_data}/quarter_of_360.json' -o '${_motion_out}/a' --frames 0 -q && \
\"$0\" render '${_motion_data}/quarter_of_360.json' -o '${_motion_out}/b' --frames 30 -q && \
mv '${_motion_out}/b/frame_0030.png' '${_motion_out}/b/frame_0000.png' && \
\"$0\" compare '${_motion_out}/a' '${_motion_out}/b' --diff-dir '${_motion_out}/ab_diff'; echo exit=$?" $<TARGET_FILE:ndrender>)
set_tests_properties(CliFullTurnFramesDiffer PROPERTIES
  PASS_REGULAR_EXPRESSION "compared 1 frames? [^\n]*: 1 differ[^\n]*\nexit=1\n$")
