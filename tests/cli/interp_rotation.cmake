# CLI tests of `ndrender interp rotation` (renderer/cli/interp_rotation_command.cpp): the
# contract's output and every bad input, each with its one-line message and exit code 2.
set(_rot tests/cli/data/rotation)
# A number printed in its shortest round-trip form that is zero up to rounding (|v| < 1e-15).
set(_zero "-?(0|[0-9.]+e-(1[5-9]|[2-9][0-9]))")

# R_X = B^X without --from: half a quarter turn is an eighth turn (cos = sin = √½).
ndrender_add_cli_test(InterpRotationHalfOfQuarterTurn
  PASS "^0\\.707106781186547[0-9]* -0\\.707106781186547[0-9]* 0\n0\\.707106781186547[0-9]* 0\\.707106781186547[0-9]* 0\n0 0 1\n$"
  ARGS interp rotation --to ${_rot}/quarter_turn_z.txt --at 0.5)
# Extrapolation: twice a quarter turn is a half-turn.
ndrender_add_cli_test(InterpRotationExtrapolates
  PASS "^-1 ${_zero} 0\n${_zero} -1 0\n0 0 1\n$"
  ARGS interp rotation --to ${_rot}/quarter_turn_z.txt --at 2)
# (B·Aᵀ)^X·A from the quarter turn back to I: X = 0 gives A exactly.
ndrender_add_cli_test(InterpRotationFromToAtZeroGivesFrom
  PASS "^0 -1 0\n1 0 0\n0 0 1\n$"
  ARGS interp rotation --from ${_rot}/quarter_turn_z.txt --to ${_rot}/identity3.txt --at 0)
ndrender_add_cli_test(InterpRotationFromToHalfway
  PASS "^0\\.70710678118654[0-9]+ 0\\.70710678118654[0-9]+ 0\n-0\\.70710678118654[0-9]+ 0\\.70710678118654[0-9]+ 0\n0 0 1\n$"
  ARGS interp rotation --from ${_rot}/quarter_turn_z.txt --to ${_rot}/identity3.txt --at 1.5)
# The half-turn rule: +π from e₁ towards e₂, so R^½ maps e₁ to e₂.
ndrender_add_cli_test(InterpRotationHalfTurnRule
  PASS "^${_zero} -1 0\n1 ${_zero} 0\n0 0 1\n$"
  ARGS interp rotation --to ${_rot}/half_turn_xy.txt --at 0.5)
ndrender_add_cli_test(InterpRotationMinusIdentityPairsAxes
  PASS "^${_zero} -1 0 0\n1 ${_zero} 0 0\n0 0 ${_zero} -1\n0 0 1 ${_zero}\n$"
  ARGS interp rotation --to ${_rot}/minus_identity4.txt --at 0.5)
# Through keys: the geodesic between the first two keys.
ndrender_add_cli_test(InterpRotationKeysGeodesic
  PASS "^0\\.707106781186547[0-9]* -0\\.707106781186547[0-9]* 0\n0\\.707106781186547[0-9]* 0\\.707106781186547[0-9]* 0\n0 0 1\n$"
  ARGS interp rotation --keys ${_rot}/keys3.json --at 0.5 --method geodesic)
# The splines on keys that turn one plane by 0, π/2, π/2 at t = 0, 1, 2: at t = ½ the angle is the
# scalar scheme's, Catmull-Rom's Hermite cubic 0.28125π and the B-spline's 23π/96 (control angles
# −π/2 (phantom), 0, π/2, π/2, weights 1, 23, 23, 1 over 48); 12 digits checked.
ndrender_add_cli_test(InterpRotationKeysCatmullRom
  PASS "^0\\.634393284163[0-9]* -0\\.773010453362[0-9]* 0\n0\\.773010453362[0-9]* 0\\.634393284163[0-9]* 0\n0 0 1\n$"
  ARGS interp rotation --keys ${_rot}/keys_bend.json --at 0.5 --method catmull-rom)
ndrender_add_cli_test(InterpRotationKeysBSpline
  PASS "^0\\.729864072697[0-9]* -0\\.683592302022[0-9]* 0\n0\\.683592302022[0-9]* 0\\.729864072697[0-9]* 0\n0 0 1\n$"
  ARGS interp rotation --keys ${_rot}/keys_bend.json --at 0.5 --method bspline)
# Outside the keys the pose holds.
ndrender_add_cli_test(InterpRotationKeysHoldAfterTheLast
  PASS "^0 -1 0\n1 0 0\n0 0 1\n$"
  ARGS interp rotation --keys ${_rot}/keys_bend.json --at 7 --method bspline)
ndrender_add_cli_test(InterpRotationMethodNeedsKeys EXIT_CODE 2
  PASS "--method applies to --keys only"
  ARGS interp rotation --to ${_rot}/identity3.txt --at 0.5 --method bspline)

# Bad inputs: one line naming the file and what is wrong, exit code 2.
ndrender_add_cli_test(InterpRotationNotOrthogonal EXIT_CODE 2
  PASS "ndrender: error: ${_rot}/not_orthogonal\\.txt: the matrix is not orthogonal: max\\|R\\^T R - I\\| = 0\\.1 exceeds the tolerance 3e-09"
  ARGS interp rotation --to ${_rot}/not_orthogonal.txt --at 0.5)
ndrender_add_cli_test(InterpRotationReflection EXIT_CODE 2
  PASS "${_rot}/reflection\\.txt: the matrix has det = -1: it is a reflection, not a rotation"
  ARGS interp rotation --from ${_rot}/reflection.txt --to ${_rot}/identity3.txt --at 0.5)
ndrender_add_cli_test(InterpRotationRaggedRows EXIT_CODE 2
  PASS "${_rot}/ragged\\.txt:2: this row has 2 numbers but the row on line 1 has 3 \\(the matrix is not square"
  ARGS interp rotation --to ${_rot}/ragged.txt --at 0.5)
ndrender_add_cli_test(InterpRotationNotSquare EXIT_CODE 2
  PASS "${_rot}/not_square\\.txt: the matrix is 2x3, not square"
  ARGS interp rotation --to ${_rot}/not_square.txt --at 0.5)
ndrender_add_cli_test(InterpRotationNaN EXIT_CODE 2
  PASS "${_rot}/nan\\.txt: entry \\(row 2, column 2\\) is NaN"
  ARGS interp rotation --to ${_rot}/nan.txt --at 0.5)
ndrender_add_cli_test(InterpRotationEmptyFile EXIT_CODE 2
  PASS "${_rot}/empty\\.txt: no matrix: the input is empty or only comments"
  ARGS interp rotation --to ${_rot}/empty.txt --at 0.5)
ndrender_add_cli_test(InterpRotationOnlyComments EXIT_CODE 2
  PASS "${_rot}/comments_only\\.txt: no matrix"
  ARGS interp rotation --to ${_rot}/comments_only.txt --at 0.5)
ndrender_add_cli_test(InterpRotationMissingFile EXIT_CODE 2
  PASS "${_rot}/does_not_exist\\.txt: cannot find the matrix file '${_rot}/does_not_exist\\.txt'. expected an existing file\n"
  ARGS interp rotation --to ${_rot}/does_not_exist.txt --at 0.5)
ndrender_add_cli_test(InterpRotationUnparsableNumber EXIT_CODE 2
  PASS "${_rot}/bad_number\\.txt:3:5: cannot read '1,0' as a number"
  ARGS interp rotation --to ${_rot}/bad_number.txt --at 0.5)
ndrender_add_cli_test(InterpRotationDimensionMismatch EXIT_CODE 2
  PASS "${_rot}/quarter_turn_2d\\.txt: the matrix is 2x2 but --from ${_rot}/identity3\\.txt is 3x3"
  ARGS interp rotation --from ${_rot}/identity3.txt --to ${_rot}/quarter_turn_2d.txt --at 0.5)
ndrender_add_cli_test(InterpRotationNeedsTo EXIT_CODE 2
  PASS "give --to B\\.txt"
  ARGS interp rotation --at 0.5)
ndrender_add_cli_test(InterpRotationNeedsAt EXIT_CODE 2
  PASS "--at is required"
  ARGS interp rotation --to ${_rot}/identity3.txt)
ndrender_add_cli_test(InterpRotationKeysNotOrthogonal EXIT_CODE 2
  PASS "${_rot}/keys_not_orthogonal\\.json:3:22: /1/matrix: the matrix is not orthogonal"
  ARGS interp rotation --keys ${_rot}/keys_not_orthogonal.json --at 0.5)
ndrender_add_cli_test(InterpRotationKeysSyntax EXIT_CODE 2
  PASS "${_rot}/keys_syntax\\.json:3:11: syntax error: found a string. expected ',' or '}' after an object member"
  ARGS interp rotation --keys ${_rot}/keys_syntax.json --at 0.5)
ndrender_add_cli_test(InterpRotationKeysBadTime EXIT_CODE 2
  PASS "${_rot}/keys_bad_time\\.json:3:9: /1/t: \"t\" is the string \"one\". expected the key's time, a number"
  ARGS interp rotation --keys ${_rot}/keys_bad_time.json --at 0.5)
ndrender_add_cli_test(InterpRotationKeysRagged EXIT_CODE 2
  PASS "${_rot}/keys_ragged\\.json:2:31: /0/matrix/1: \"matrix\".1. has 1 numbers. expected 2, as many as the first row"
  ARGS interp rotation --keys ${_rot}/keys_ragged.json --at 0.5)
# Rows of no numbers: one line (the rotation-keys fuzzer found Eigen's undefined behaviour here).
ndrender_add_cli_test(InterpRotationKeysEmptyRows EXIT_CODE 2
  PASS "^ndrender: error: [^\n]*keys_empty_rows\\.json:2:23: /0/matrix/0: \"matrix\".0. is empty. expected a row of numbers"
  ARGS interp rotation --keys ${_rot}/keys_empty_rows.json --at 0.5)
ndrender_add_cli_test(InterpRotationUnknownMethod EXIT_CODE 2
  PASS "--method: unknown method 'cubic' \\(expected geodesic, catmull-rom or bspline\\)"
  ARGS interp rotation --keys ${_rot}/keys3.json --at 0.5 --method cubic)
ndrender_add_cli_test(InterpRotationKeysExcludeTo EXIT_CODE 2
  PASS "excludes"
  ARGS interp rotation --keys ${_rot}/keys3.json --to ${_rot}/identity3.txt --at 0.5)

# Keys closer than the readers accept (math/pose_path.h keys_far_enough_apart) fail at the key's
# time in the keys file, not inside the spline; at 1e-12 apart as at 5e-324.
ndrender_add_cli_test(InterpRotationKeysTooClose EXIT_CODE 2
  PASS "${_rot}/keys_too_close\\.json:3:9: /1/t: \"t\" is 5e-324, only 4.94066e-324 after the previous key's time. expected keys at least 1e-9 apart"
  ARGS interp rotation --keys ${_rot}/keys_too_close.json --at 0.5 --method catmull-rom)
ndrender_add_cli_test(InterpRotationKeysTooCloseSmallGap EXIT_CODE 2
  PASS "${_rot}/keys_too_close_small\\.json:3:9: /1/t: \"t\" is 1e-12, only 1e-12 after"
  ARGS interp rotation --keys ${_rot}/keys_too_close_small.json --at 0.5)
# Every JSON input follows core/json_reader.h's rules: a key twice, an unknown key.
ndrender_add_cli_test(InterpRotationKeysDuplicateKey EXIT_CODE 2
  PASS "${_rot}/keys_duplicate\\.json:2:40: /0/t: \"t\" is given twice \\(first at line 2, column 4\\)"
  ARGS interp rotation --keys ${_rot}/keys_duplicate.json --at 0.5)
ndrender_add_cli_test(InterpRotationKeysUnknownKey EXIT_CODE 2
  PASS "${_rot}/keys_unknown_key\\.json:2:40: /0/matrx: unknown key \"matrx\" in the key \\(did you mean \"matrix\"\\?\\). expected one of t, matrix"
  ARGS interp rotation --keys ${_rot}/keys_unknown_key.json --at 0.5)
# Inputs must be regular files: a folder, a device.
ndrender_add_cli_test(InterpRotationKeysFolder EXIT_CODE 2
  PASS "${_rot}: the keys file '${_rot}' is a folder. expected a file\n\\[exit 2\\]"
  ARGS interp rotation --keys ${_rot} --at 0.5)
ndrender_add_cli_test(InterpRotationMatrixDevice EXIT_CODE 2
  PASS "/dev/zero: the matrix file '/dev/zero' is a device, not a regular file. expected a file\n\\[exit 2\\]"
  ARGS interp rotation --to /dev/zero --at 0.5)
ndrender_add_cli_test(InterpRotationMatrixFolder EXIT_CODE 2
  PASS "${_rot}: the matrix file '${_rot}' is a folder. expected a file\n\\[exit 2\\]"
  ARGS interp rotation --to ${_rot} --at 0.5)
