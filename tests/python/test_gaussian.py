"""Gaussian interpolation and the Bhattacharyya distance from Python, against the CLI."""

import json

import numpy as np
import pytest

import ndrender
from conftest import random_rotation, run_cli


def gaussian(n, seed):
    rng = np.random.default_rng(seed)
    e = random_rotation(n, seed + 100)
    cov = e @ np.diag(rng.uniform(0.2, 3.0, n)) @ e.T
    return rng.standard_normal(n), (cov + cov.T) / 2


def write_gaussian(path, mean, cov):
    # json.dumps writes repr() of each float: the CLI reads back the same doubles.
    path.write_text(json.dumps({"mean": mean.tolist(), "cov": cov.tolist()}))
    return path


def read_gaussian(text):
    g = json.loads(text)
    return np.array(g["mean"]), np.array(g["cov"])


@pytest.mark.parametrize("method", ndrender.gaussian_methods())
def test_interpolate_gaussian_equals_the_cli_bit_for_bit(tmp_path, method):
    m0, c0 = gaussian(5, 1)
    m1, c1 = gaussian(5, 2)
    p0 = write_gaussian(tmp_path / "g0.json", m0, c0)
    p1 = write_gaussian(tmp_path / "g1.json", m1, c1)
    for x in [0.3, 1.0]:
        out = run_cli("interp", "gaussian", "--from", p0, "--to", p1, "--at", repr(x),
                      "--method", method).stdout
        mean, cov = ndrender.interpolate_gaussian(m0, c0, m1, c1, x, method=method)
        cli_mean, cli_cov = read_gaussian(out)
        assert np.array_equal(mean, cli_mean) and np.array_equal(cov, cli_cov), (method, x)


def test_vectorised_over_x():
    m0, c0 = gaussian(4, 3)
    m1, c1 = gaussian(4, 4)
    xs = np.linspace(0, 1, 6).reshape(2, 3)
    means, covs = ndrender.interpolate_gaussian(m0, c0, m1, c1, xs)
    assert means.shape == (2, 3, 4) and covs.shape == (2, 3, 4, 4)
    g = ndrender.GaussianInterpolation(m0, c0, m1, c1)
    for idx in np.ndindex(2, 3):
        mean, cov = g(float(xs[idx]))
        assert np.array_equal(means[idx], mean) and np.array_equal(covs[idx], cov)
    # The paper's path starts and ends at the two Gaussians (to rounding: the covariance is
    # rebuilt as E Λ Eᵀ, a few ulps of its entries).
    np.testing.assert_allclose(covs[0, 0], c0, atol=1e-13)
    np.testing.assert_allclose(covs[1, 2], c1, atol=1e-13)
    mean, axes, lengths = g.frame_at(0.5)
    assert axes.shape == (4, 4) and lengths.shape == (4,)
    assert np.linalg.det(axes) == pytest.approx(1.0, abs=1e-12)


def test_bhattacharyya_equals_the_cli(tmp_path):
    m0, c0 = gaussian(6, 5)
    m1, c1 = gaussian(6, 6)
    p0 = write_gaussian(tmp_path / "g0.json", m0, c0)
    p1 = write_gaussian(tmp_path / "g1.json", m1, c1)
    cli = float(run_cli("bhattacharyya", p0, p1).stdout)  # %.17g: exact
    assert ndrender.bhattacharyya(m0, c0, m1, c1) == cli
    assert ndrender.bhattacharyya(m0, c0, m0, c0) == 0.0


def test_gaussian_errors():
    m0, c0 = gaussian(3, 7)
    not_spd = np.diag([1.0, -1.0, 1.0])
    with pytest.raises(ndrender.InputError) as info:
        ndrender.interpolate_gaussian(m0, not_spd, m0, c0, 0.5)
    assert info.value.file == "first Gaussian"
    assert "positive definite" in info.value.message
    with pytest.raises(ndrender.InputError):
        ndrender.interpolate_gaussian(m0, c0, m0[:2], c0[:2, :2], 0.5)
    with pytest.raises(ndrender.InputError) as info:
        ndrender.interpolate_gaussian(m0, c0, m0, c0, 0.5, method="geodesic")
    assert "paper" in str(info.value)
    with pytest.raises(ndrender.InputError):
        ndrender.bhattacharyya(m0, not_spd, m0, c0)
    # Linear extrapolation far beyond [0, 1] loses positive definiteness: refused, naming x.
    m1, c1 = gaussian(3, 8)
    with pytest.raises(ndrender.InputError) as info:
        ndrender.interpolate_gaussian(m0, c0 * 100, m1, c1 * 0.01, 50.0, method="linear")
    assert "x = 50" in str(info.value)
