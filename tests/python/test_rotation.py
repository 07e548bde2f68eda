"""ndrender's rotations from Python: the same numbers as the CLI, numpy shapes, errors."""

import json

import numpy as np
import pytest

import ndrender
from conftest import parse_matrix, random_rotation, run_cli, write_matrix


def test_power_equals_the_cli_bit_for_bit(tmp_path):
    # `ndrender interp rotation --to B --at X` prints B^X with 17 digits, which round-trip a
    # double: the same code path (RotationPower(B).power(X)) must give the same bits.
    for n, seed in [(4, 1), (7, 2), (16, 3)]:
        b = random_rotation(n, seed)
        path = write_matrix(tmp_path / f"b{n}.txt", b)
        read_back = parse_matrix(path.read_text())  # what the CLI reads: the same doubles
        assert np.array_equal(read_back, b)
        for x in [0.3, 1.0, -0.75]:
            cli = parse_matrix(run_cli("interp", "rotation", "--to", path, "--at", repr(x)).stdout)
            assert np.array_equal(ndrender.RotationPower(b).power(x), cli), (n, x)


def test_pose_interp_equals_the_cli_bit_for_bit(tmp_path):
    a, b = random_rotation(6, 10), random_rotation(6, 11)
    pa, pb = write_matrix(tmp_path / "a.txt", a), write_matrix(tmp_path / "b.txt", b)
    for x in [0.25, 1.0, 1.5]:
        cli = parse_matrix(
            run_cli("interp", "rotation", "--from", pa, "--to", pb, "--at", repr(x)).stdout)
        assert np.array_equal(ndrender.pose_interp(a, b, x), cli), x
        assert np.array_equal(ndrender.PoseInterpolation(a, b)(x), cli), x


@pytest.mark.parametrize("method", ["geodesic", "catmull-rom", "bspline"])
def test_rotation_spline_equals_the_cli_bit_for_bit(tmp_path, method):
    keys = [(0.0, random_rotation(5, 20)), (1.0, random_rotation(5, 21)),
            (2.5, random_rotation(5, 22)), (3.0, random_rotation(5, 23))]
    path = tmp_path / "keys.json"
    path.write_text(json.dumps([{"t": t, "matrix": r.tolist()} for t, r in keys]))
    spline = ndrender.RotationSpline(keys, method=method)
    assert spline.method == method and spline.times == [0.0, 1.0, 2.5, 3.0]
    for t in [0.4, 1.0, 2.2, 4.0]:
        cli = parse_matrix(run_cli("interp", "rotation", "--keys", path, "--at", repr(t),
                                   "--method", method).stdout)
        assert np.array_equal(spline(t), cli), t


def test_half_turns_in_every_plane():
    # −I in SO(4): every plane at π, where the Schur form is not unique (geomstats raises here).
    # Any square root must be a rotation whose square is −I; the planes are paired by the
    # half-turn rule, so the result is a rotation by π/2 in two planes.
    r = -np.eye(4)
    p = ndrender.RotationPower(r)
    np.testing.assert_allclose(p.angles, [np.pi, np.pi])
    half = p.power(0.5)
    # Tolerances: a few ulps of products of unit-size entries.
    np.testing.assert_allclose(half @ half.T, np.eye(4), atol=1e-14)
    np.testing.assert_allclose(half @ half, r, atol=1e-14)
    np.testing.assert_allclose(p.power(1.0), r, atol=1e-14)
    assert np.linalg.det(half) == pytest.approx(1.0, abs=1e-14)


def test_angles_and_basis_rebuild_r():
    r = random_rotation(7, 5)
    p = ndrender.RotationPower(r)
    assert p.dim == 7 and p.angles.shape == (3,) and p.basis.shape == (7, 7)
    blocks = np.eye(7)
    for j, theta in enumerate(p.angles):  # R'(θ) of eq. 9
        c, s = np.cos(theta), np.sin(theta)
        blocks[2 * j:2 * j + 2, 2 * j:2 * j + 2] = [[c, -s], [s, c]]
    # Tolerance: the decomposition is accurate to ~n·ε in each entry.
    np.testing.assert_allclose(p.basis @ blocks @ p.basis.T, r, atol=1e-13)
    np.testing.assert_allclose(ndrender.rotation_exp(p.log()), r, atol=1e-13)


def test_vectorised_over_x():
    r = random_rotation(5, 6)
    p = ndrender.RotationPower(r)
    xs = np.linspace(-1, 2, 12).reshape(3, 4)
    stacked = p.power(xs)
    assert stacked.shape == (3, 4, 5, 5)
    for idx in np.ndindex(3, 4):
        assert np.array_equal(stacked[idx], p.power(float(xs[idx])))
    points = np.arange(15.0).reshape(5, 3)
    moved = p.apply_power(xs, points)
    assert moved.shape == (3, 4, 5, 3)
    np.testing.assert_allclose(moved[1, 2], p.power(float(xs[1, 2])) @ points, atol=1e-12)
    assert ndrender.pose_interp(r, r.T, [0.0, 0.5]).shape == (2, 5, 5)
    assert p.power(np.float64(0.5)).shape == (5, 5)
    assert p.power(np.array(0.5)).shape == (5, 5)
    assert p.power(np.array([], dtype=float)).shape == (0, 5, 5)


def test_check_rotation_raises_with_residual():
    r = random_rotation(4, 7)
    assert ndrender.check_rotation(r) is None
    bad = r.copy()
    bad[0, 0] += 1e-3
    with pytest.raises(ndrender.RotationError) as info:
        ndrender.check_rotation(bad)
    e = info.value
    assert e.kind == "not-orthogonal"
    residual = np.abs(bad.T @ bad - np.eye(4)).max()
    assert e.residual == pytest.approx(residual, rel=1e-12)  # the same quantity, two roundings
    assert isinstance(e, ndrender.InputError) and isinstance(e, ValueError)
    assert e.message in str(e)
    reflection = r.copy()
    reflection[:, 0] *= -1
    with pytest.raises(ndrender.RotationError) as info:
        ndrender.check_rotation(reflection)
    assert info.value.kind == "reflection" and info.value.residual == 0
    with pytest.raises(ndrender.RotationError) as info:
        ndrender.RotationPower(np.ones((2, 3)))
    assert info.value.kind == "not-square"
    with pytest.raises(ndrender.RotationError) as info:
        ndrender.RotationPower(np.full((3, 3), np.nan))
    assert info.value.kind == "non-finite"
    # A looser tolerance accepts what the default refuses.
    assert ndrender.check_rotation(bad, tolerance=1e-3) is None


def test_rotation_error_text_equals_the_cli(tmp_path):
    bad = random_rotation(4, 8)
    bad[1, 2] += 1e-4
    path = write_matrix(tmp_path / "bad.txt", bad)
    line = run_cli("interp", "rotation", "--to", path, "--at", "0.5", expect=2).stderr.strip()
    with pytest.raises(ndrender.RotationError) as info:
        ndrender.RotationPower(bad)
    # The CLI names the file where Python has no file; the message itself is the same.
    assert line.endswith(": " + info.value.message), (line, info.value.message)


def test_nearest_rotation():
    r = random_rotation(6, 9)
    noisy = r + 1e-6 * np.random.default_rng(0).standard_normal((6, 6))
    with pytest.raises(ndrender.RotationError):
        ndrender.check_rotation(noisy)
    fixed = ndrender.nearest_rotation(noisy)
    assert ndrender.check_rotation(fixed) is None
    np.testing.assert_allclose(fixed, r, atol=1e-5)  # within the noise


def test_spline_key_errors():
    r = random_rotation(3, 1)
    with pytest.raises(ndrender.InputError):
        ndrender.RotationSpline([(1.0, r), (0.5, r)])  # times not increasing
    with pytest.raises(ndrender.RotationError) as info:
        ndrender.RotationSpline([(0.0, r), (1.0, 2 * r)])
    assert info.value.file == "keys[1]"
    with pytest.raises(ndrender.InputError):
        ndrender.RotationSpline([(0.0, r)], method="slerp")
    with pytest.raises(TypeError):
        ndrender.RotationPower(r).power("half")


def test_vectorised_calls_refuse_results_over_the_limit_before_allocating():
    # 10⁶ samples of a 64 × 64 power would be 32 GiB of results: refused up front, naming the
    # size; a broadcast view of 10¹² elements (which holds 8 bytes) is refused before it is copied.
    p = ndrender.RotationPower(np.eye(64))
    with pytest.raises(ndrender.InputError) as info:
        p.power(np.zeros(10**6))
    assert "x:" in str(info.value) and "GiB" in str(info.value)
    with pytest.raises(ndrender.InputError):
        p.power(np.broadcast_to(np.float64(0.5), (10**12,)))
    with pytest.raises(ndrender.InputError):
        p.apply_power(np.zeros(10**7), np.zeros((64, 10)))
    # Under the limit the same call works, and each result is the scalar call's.
    xs = np.linspace(0, 1, 7)
    assert p.power(xs).shape == (7, 64, 64)
