"""Plane tours from Python: Scene.projection_frame against an independent numpy implementation of
the Grassmann geodesic of Buja, Cook, Asimov and Hurley (2005), written here from the paper's
description (not from ndrender's code), Scene.pose against it, and Scene.pose against
`ndrender check --pose` for the gallery's tours (the same numbers, bit for bit)."""

import numpy as np
import pytest

import ndrender
from conftest import SOURCE_DIR, parse_matrix, random_rotation, run_cli


def buja_geodesic(fa, fz):
    """The paper's interpolation from plane Fa to plane Fz: principal directions from the SVD of
    Fa'Fz, Gz orthonormalised against Ga by Gram-Schmidt, each Ga_i turned towards its partner by
    t*tau_i, then rotated back into Fa's frame by Va'. Returns f(t)."""
    va, lam, vzt = np.linalg.svd(fa.T @ fz)
    ga, gz = fa @ va, fz @ vzt.T
    tau = np.arccos(np.clip(lam, -1.0, 1.0))
    gstar = np.zeros_like(gz)
    for i in range(gz.shape[1]):
        v = gz[:, i] - ga @ (ga.T @ gz[:, i])
        v -= gstar[:, :i] @ (gstar[:, :i].T @ v)
        norm = np.linalg.norm(v)
        gstar[:, i] = v / norm if norm > 1e-12 else 0.0
    return lambda t: (ga * np.cos(t * tau) + gstar * np.sin(t * tau)) @ va.T


def planned_plane_tour(targets, frames_per_target):
    return ndrender.Scene.from_dict({
        "dim": targets[0].shape[0],
        "camera": {"projection": "orthographic"},
        "objects": [{"shape": "cross-polytope", "tour": {
            "type": "planned", "path": "planes", "frames_per_target": frames_per_target,
            "targets": [{"matrix": r.tolist()} for r in targets]}}]})


def test_plane_tour_matches_an_independent_implementation_of_buja_et_al():
    n, per = 7, 8
    targets = [random_rotation(n, seed) for seed in (101, 102, 103, 104)]
    scene = planned_plane_tour(targets, per)
    # The targets as the loader keeps them (snapped to the nearest rotation: a change of 1e-16).
    frame = targets[0][:2].T
    worst = 0.0
    for m in range(1, len(targets)):
        path = buja_geodesic(frame, targets[m][:2].T)
        for k in range(per + 1):
            f = scene.projection_frame((m - 1) * per + k)
            worst = max(worst, np.abs(f - path(k / per)).max())
        frame = path(1.0)  # the next step starts from the frame this one arrived with
    # 1e-9: the bound; both are exact to ~1e-14 (the poses are accumulated over the steps,
    # and the two SVDs may differ in the sign of a singular pair, which the products undo).
    assert worst < 1e-9, worst


def test_pose_is_the_frame_the_picture_uses():
    targets = [random_rotation(5, seed) for seed in (7, 8)]
    scene = planned_plane_tour(targets, 10)
    for t in [0, 3.5, 10]:
        r, translation = scene.pose(t)
        assert r.shape == (5, 5) and translation.shape == (5,)
        assert np.abs(r @ r.T - np.eye(5)).max() < 1e-12
        assert np.abs(translation).max() == 0
        assert np.array_equal(scene.projection_frame(t), r[:2].T)
    assert np.abs(scene.pose(0)[0] - targets[0]).max() < 1e-12
    with pytest.raises(IndexError):
        scene.pose(0, object=1)


def test_a_perspective_camera_has_a_three_column_frame():
    scene = ndrender.Scene.from_dict({"dim": 5, "objects": [{"shape": "hypercube", "tour": {
        "type": "grand", "targets": 2, "path": "planes"}}]})
    assert scene.projection_frame(30).shape == (5, 3)


@pytest.mark.parametrize("name", ["guided_tour_6d", "tour_6d_clusters", "slice_tour_4d"])
def test_pose_is_what_check_prints(name):
    path = SOURCE_DIR / "scenes" / (name + ".json")
    scene = ndrender.Scene.load(str(path))
    for t in [0, 1, 17.25, 60, 101.5, 1e6, -3]:
        out = run_cli("check", path, "--pose", t).stdout
        numbers = parse_matrix("\n".join(l for l in out.splitlines() if not l.startswith("#")))
        r, translation = scene.pose(t)
        # The one definition (scene/scene_pose.h) printed at 17 digits, which round-trip a double.
        assert np.array_equal(numbers[:-1], r), (name, t)
        assert np.array_equal(numbers[-1], translation), (name, t)


def test_the_gallery_guided_tour_finds_the_hidden_plane():
    """scenes/guided_hidden_8d.json (the README's GIF): the plane of the four clusters' means, an
    estimate of the hidden plane from the data's class column (which the index never sees), is
    far from the first view and close to the last."""
    path = SOURCE_DIR / "scenes" / "guided_hidden_8d.json"
    lines = (SOURCE_DIR / "scenes" / "data" / "hidden_square_8d.csv").read_text().splitlines()
    rows = [line.split(",") for line in lines[2:]]  # after the comment and the header
    x = np.array([[float(v) for v in r[:8]] for r in rows])
    label = np.array([r[8] for r in rows])
    means = np.stack([x[label == c].mean(axis=0) for c in ("a", "b", "c", "d")])
    hidden = np.linalg.qr((means[1:] - means[0]).T)[0][:, :2]  # the square's sides span it
    assert np.linalg.matrix_rank(means[1:] - means[0], tol=0.5) == 2

    def largest_angle(f):
        s = np.linalg.svd(f.T @ hidden, compute_uv=False)
        return np.degrees(np.arccos(np.clip(s.min(), -1.0, 1.0)))

    scene = ndrender.Scene.load(str(path))
    # 45° and 15°: the bound at the end; the start is one blob, far from the plane.
    assert largest_angle(scene.projection_frame(0)) > 45
    assert largest_angle(scene.projection_frame(scene.frame_count - 1)) < 15
