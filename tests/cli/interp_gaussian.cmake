# `ndrender interp gaussian` and `ndrender bhattacharyya` as a user runs them.
# Numbers are checked against an independent numpy implementation in tests/experiment
# (reference_gaussian.py); here: the output format, exact cases, and every bad input.
# The PASS regexes write '.' for a literal [ or ] and for ';': CMake does not split a list at a
# ';' inside unbalanced square brackets, which would swallow the ARGS.
set(_g ${NDRENDER_SOURCE_DIR}/tests/cli/data/gaussian)

# x = 0 gives the mean back exactly: (1−0)μ₀ + 0·μ₁ = μ₀ in floating point.
ndrender_add_cli_test(InterpGaussianAtZeroKeepsTheMean EXIT_CODE 0
  PASS "^.\n  \"mean\": .1, 2, 3.,\n  \"cov\": .\n"
  ARGS interp gaussian --from ${_g}/g0.json --to ${_g}/g1.json --at 0)
# Linear (eq. 20) at 0.5 of these entries is exact in binary: (Σ₀ + Σ₁)/2.
ndrender_add_cli_test(InterpGaussianLinearMidpointIsExact EXIT_CODE 0
  PASS "\"mean\": \\[0, 1, 4\\],\n  \"cov\": \\[\n    \\[3, 0.5, 0.25\\],\n    \\[0.5, 4, -0.25\\],\n    \\[0.25, -0.25, 2.5\\]\n  \\]\n}"
  ARGS interp gaussian --from ${_g}/g0.json --to ${_g}/g1.json --at 0.5 --method linear)
# 17 significant digits: 0.1 is printed as 0.10000000000000001.
ndrender_add_cli_test(InterpGaussianPrintsSeventeenDigits EXIT_CODE 0
  PASS "\"mean\": \\[0.20000000000000001\\]"
  ARGS interp gaussian --from ${_g}/one_d_0.json --to ${_g}/one_d_2.json --at 0.1 --method linear)
foreach(m paper linear log-euclidean affine-invariant bures-wasserstein paper-matched)
  ndrender_add_cli_test(InterpGaussianMethod-${m} EXIT_CODE 0
    PASS "^.\n  \"mean\": .[-0-9.e, ]+.,\n  \"cov\": .\n(    .[-0-9.e, ]+.,?\n)(    .[-0-9.e, ]+.,?\n)(    .[-0-9.e, ]+.\n)  .\n.\n.exit 0.\n"
    ARGS interp gaussian --from ${_g}/g0.json --to ${_g}/g1.json --at 0.3 --method ${m})
endforeach()
ndrender_add_cli_test(InterpGaussianUnknownMethod EXIT_CODE 2
  PASS "unknown Gaussian interpolation method 'spline'. expected one of: paper, linear, log-euclidean"
  ARGS interp gaussian --from ${_g}/g0.json --to ${_g}/g1.json --at 0.3 --method spline)
ndrender_add_cli_test(InterpGaussianMissingFile EXIT_CODE 2
  PASS "ndrender: error: [^\n]*nope.json: cannot find the Gaussian file '[^\n]*nope.json'. expected an existing file\n\\[exit 2\\]"
  ARGS interp gaussian --from ${_g}/g0.json --to ${_g}/nope.json --at 0.3)
ndrender_add_cli_test(InterpGaussianBadJsonHasLineAndColumn EXIT_CODE 2
  PASS "bad_syntax.json:3:1: syntax error: found '}'. expected ',' or '.' after an array element\n.exit 2.\n"
  ARGS interp gaussian --from ${_g}/bad_syntax.json --to ${_g}/g1.json --at 0.3)
ndrender_add_cli_test(InterpGaussianNaN EXIT_CODE 2
  PASS "nan.json:1:14: syntax error: found 'N'. expected a value"
  ARGS interp gaussian --from ${_g}/nan.json --to ${_g}/g2d.json --at 0.3)
ndrender_add_cli_test(InterpGaussianNotPositiveDefinite EXIT_CODE 2
  PASS "not_spd.json:1:25: /cov: is not positive definite \\(smallest eigenvalue -1\\)"
  ARGS interp gaussian --from ${_g}/g2d.json --to ${_g}/not_spd.json --at 0.3)
ndrender_add_cli_test(InterpGaussianSingular EXIT_CODE 2
  PASS "singular.json:1:25: /cov: is numerically singular"
  ARGS interp gaussian --from ${_g}/singular.json --to ${_g}/g2d.json --at 0.3)
ndrender_add_cli_test(InterpGaussianNotSymmetric EXIT_CODE 2
  PASS "not_symmetric.json:1:25: /cov: is not symmetric: entry \\[1\\]\\[0\\] = 0.25 but \\[0\\]\\[1\\] = 0.5"
  ARGS interp gaussian --from ${_g}/not_symmetric.json --to ${_g}/g2d.json --at 0.3)
ndrender_add_cli_test(InterpGaussianNotSquare EXIT_CODE 2
  PASS "non_square.json:1:26: /cov/0: \"cov\".0. has 3 numbers. expected 2, one per entry of the mean"
  ARGS interp gaussian --from ${_g}/non_square.json --to ${_g}/g2d.json --at 0.3)
ndrender_add_cli_test(InterpGaussianEmptyFile EXIT_CODE 2
  PASS "empty.json:1:1: the file is empty. expected a JSON value"
  ARGS interp gaussian --from ${_g}/empty.json --to ${_g}/g2d.json --at 0.3)
ndrender_add_cli_test(InterpGaussianDimensionMismatch EXIT_CODE 2
  PASS "g2d.json: is a 2-D Gaussian but [^\n]*g0.json is 3-D. expected the same dimension"
  ARGS interp gaussian --from ${_g}/g0.json --to ${_g}/g2d.json --at 0.3)
ndrender_add_cli_test(InterpGaussianNonFiniteX EXIT_CODE 2
  PASS "--at is nan. expected a finite number"
  ARGS interp gaussian --from ${_g}/g0.json --to ${_g}/g1.json --at nan)
ndrender_add_one_line_test(InterpGaussianOverflow EXIT_CODE 2
  PASS "^ndrender: error: x = 1e.300: the interpolated Gaussian overflows double precision
"
  ARGS interp gaussian --from ${_g}/g0.json --to ${_g}/g1.json --at 1e300)

# An extrapolation that is no Gaussian is refused, naming x and why (math/gaussian_interpolation.h).
# Linear (eq. 20) from I to diag(4, 0.5) is diag(1 + 3x, 1 − x/2): positive definite only for
# −1/3 < x < 2, exactly singular at x = 2 (−1·1 + 2·0.5 = 0 in binary), and at x = 1.5 still fine.
ndrender_add_cli_test(InterpGaussianLinearExtrapolationInsideTheCone EXIT_CODE 0
  PASS "\"cov\": .
    .5.5, 0.,
    .0, 0.25.
"
  ARGS interp gaussian --from ${_g}/g2d.json --to ${_g}/stretched_2d.json --at 1.5 --method linear)
ndrender_add_one_line_test(InterpGaussianLinearExtrapolationNotPositiveDefinite EXIT_CODE 2
  PASS "^ndrender: error: x = 3: the linear interpolation's covariance is not positive definite \\(smallest eigenvalue -0.5\\), so it is no Gaussian. an extrapolation \\(x outside .0, 1.\\) can leave the positive definite matrices\n"
  ARGS interp gaussian --from ${_g}/g2d.json --to ${_g}/stretched_2d.json --at 3 --method linear)
ndrender_add_one_line_test(InterpGaussianLinearExtrapolationBelowZero EXIT_CODE 2
  PASS "^ndrender: error: x = -1: the linear interpolation's covariance is not positive definite \\(smallest eigenvalue -2\\)"
  ARGS interp gaussian --from ${_g}/g2d.json --to ${_g}/stretched_2d.json --at -1 --method linear)
ndrender_add_one_line_test(InterpGaussianLinearExtrapolationSingular EXIT_CODE 2
  PASS "^ndrender: error: x = 2: the linear interpolation's covariance is not positive definite \\(smallest eigenvalue 0\\)"
  ARGS interp gaussian --from ${_g}/g2d.json --to ${_g}/stretched_2d.json --at 2 --method linear)
# The paper's axis lengths (eq. 17) from (2, 1) to (3, 2) are (2 + x, 1 + x): at x = −1 the
# second is 0, at x = −2 the first (exactly 0 in binary: not positive definite).
ndrender_add_one_line_test(InterpGaussianPaperAxisThroughZero EXIT_CODE 2
  PASS "^ndrender: error: x = -1: the paper interpolation's covariance is not positive definite \\(smallest eigenvalue 0\\)"
  ARGS interp gaussian --from ${_g}/axes_2_1.json --to ${_g}/axes_3_2.json --at -1)
ndrender_add_one_line_test(InterpGaussianPaperOtherAxisThroughZero EXIT_CODE 2
  PASS "^ndrender: error: x = -2: the paper interpolation's covariance is not positive definite \\(smallest eigenvalue 0\\)"
  ARGS interp gaussian --from ${_g}/axes_2_1.json --to ${_g}/axes_3_2.json --at -2)
ndrender_add_cli_test(InterpGaussianPaperExtrapolationBetweenZeros EXIT_CODE 0
  PASS "\"cov\": .
    .0.25, 0.,
    .0, 0.25.
"
  ARGS interp gaussian --from ${_g}/axes_2_1.json --to ${_g}/axes_3_2.json --at -1.5)
ndrender_add_cli_test(InterpGaussianMissingOption EXIT_CODE 2
  PASS "--at is required"
  ARGS interp gaussian --from ${_g}/g0.json --to ${_g}/g1.json)

# D = Δμ²/(4(σ₀²+σ₁²)) = 4/8 for unit variances 2 apart: exactly 0.5.
ndrender_add_cli_test(BhattacharyyaOneDimensionalClosedForm EXIT_CODE 0
  PASS "^0.5\n\\[exit 0\\]"
  ARGS bhattacharyya ${_g}/one_d_0.json ${_g}/one_d_2.json)
ndrender_add_cli_test(BhattacharyyaOfItselfIsZero EXIT_CODE 0
  PASS "^0\n\\[exit 0\\]"
  ARGS bhattacharyya ${_g}/g1.json ${_g}/g1.json)
ndrender_add_cli_test(BhattacharyyaDimensionMismatch EXIT_CODE 2
  PASS "g2d.json: is a 2-D Gaussian but [^\n]*g0.json is 3-D"
  ARGS bhattacharyya ${_g}/g0.json ${_g}/g2d.json)
ndrender_add_cli_test(BhattacharyyaNotPositiveDefinite EXIT_CODE 2
  PASS "not_spd.json:1:25: /cov: is not positive definite"
  ARGS bhattacharyya ${_g}/not_spd.json ${_g}/g2d.json)
ndrender_add_cli_test(BhattacharyyaMissingFile EXIT_CODE 2
  PASS "nope.json: cannot find the Gaussian file"
  ARGS bhattacharyya ${_g}/nope.json ${_g}/g2d.json)

# Every JSON input follows core/json_reader.h's rules, Gaussian files too: a key twice, a folder,
# a device.
ndrender_add_cli_test(InterpGaussianDuplicateKey EXIT_CODE 2
  PASS "duplicate_key\\.json:3:2: /cov: \"cov\" is given twice \\(first at line 2, column 2\\). expected each key once\n\\[exit 2\\]"
  ARGS interp gaussian --from ${_g}/duplicate_key.json --to ${_g}/g2d.json --at 0.3)
ndrender_add_cli_test(InterpGaussianFolder EXIT_CODE 2
  PASS "the Gaussian file '${_g}' is a folder. expected a file\n\\[exit 2\\]"
  ARGS interp gaussian --from ${_g} --to ${_g}/g2d.json --at 0.3)
ndrender_add_cli_test(BhattacharyyaDevice EXIT_CODE 2
  PASS "the Gaussian file '/dev/zero' is a device, not a regular file. expected a file\n\\[exit 2\\]"
  ARGS bhattacharyya /dev/zero ${_g}/g2d.json)
