"""vislab.streamlines and vislab.lic against analytic flows and their command-line twins."""
import json

import numpy as np
import pytest

import vislab

N = 41
Y, X = np.mgrid[0:N, 0:N].astype(np.float32)
ROTATION = np.stack([-(Y - 20), X - 20], axis=-1).astype(np.float32)  # circles about (20, 20)


def test_rk4_streamlines_of_a_rotation_stay_on_their_circles():
    seeds = np.array([[25.0, 20.0], [30.0, 20.0]])
    lines = vislab.streamlines(ROTATION, seeds, integrator="rk4", step=0.25, max_length=60)
    assert len(lines) == 2
    for line, seed, r in zip(lines, seeds, (5, 10)):
        assert line.shape[1] == 2 and np.allclose(line[0], seed)  # the seed first
        radius = np.hypot(line[:, 0] - 20, line[:, 1] - 20)
        assert np.abs(radius - r).max() < 1e-3  # the bilinear field is exact for a linear flow; RK4's error is tiny
        arc = np.hypot(*np.diff(line, axis=0).T).sum()
        assert arc == pytest.approx(60, abs=0.3)  # stopped by max_length (going round again)
    euler = vislab.streamlines(ROTATION, seeds[:1], integrator="euler", step=0.25, max_length=60)[0]
    assert np.hypot(euler[-1, 0] - 20, euler[-1, 1] - 20) > 5.1  # Euler spirals outwards


def test_streamlines_equal_the_command_line(binary, tmp_path):
    np.save(tmp_path / "v.npy", ROTATION)
    binary("streamlines", tmp_path / "v.npy", "--seeds", "rake:22,20,35,20,4", "--direction", "both", "--out",
           tmp_path / "l.json")
    cli = json.loads((tmp_path / "l.json").read_text())["streamlines"]
    mine = vislab.streamlines(ROTATION, "rake:22,20,35,20,4", direction="both")
    assert len(mine) == len(cli) == 8
    for a, b in zip(mine, cli):
        np.testing.assert_allclose(a, np.array(b["points"]), rtol=1e-5, atol=1e-5)  # JSON: 6 significant digits
    with pytest.raises(ValueError, match="integrator: 'rk3' is not a choice"):
        vislab.streamlines(ROTATION, "grid:2x2", integrator="rk3")


def test_lic_smears_the_noise_along_the_flow(binary, tmp_path):
    along_x = np.zeros((64, 64, 2), np.float32)
    along_x[..., 0] = 1
    img = vislab.lic(along_x, length=10)
    assert img.shape == (64, 64) and 0 <= img.min() and img.max() <= 1
    # averaged along x: neighbours along the flow differ far less than across it
    assert np.abs(np.diff(img, axis=1)).mean() < 0.3 * np.abs(np.diff(img, axis=0)).mean()
    np.save(tmp_path / "v.npy", ROTATION)
    binary("lic", tmp_path / "v.npy", "--length", "8", "--out", tmp_path / "l.npy")
    np.testing.assert_array_equal(vislab.lic(ROTATION, length=8), np.load(tmp_path / "l.npy"))
    with pytest.raises(ValueError, match="field: expected an \\(H, W, 2\\) array"):
        vislab.lic(np.zeros((4, 4)))


def test_glyphs_of_a_uniform_flow_by_hand():
    flow = np.zeros((40, 60, 2), np.float32)
    flow[..., 1] = 2.0  # along +y (rows), speed 2
    g = vislab.glyphs(flow, grid=(6, 4), scale=0.8)
    assert g["base"].shape == (24, 2) and g["tip"].shape == (24, 2)
    # centres of a 6 x 4 partition of the cells' extent [-0.5, 59.5) x [-0.5, 39.5): cells of 10 x 10
    np.testing.assert_allclose(np.unique(g["base"][:, 0]), 10 * np.arange(6) + 4.5)
    np.testing.assert_allclose(np.unique(g["base"][:, 1]), 10 * np.arange(4) + 4.5)
    # the largest speed gets scale x the smaller side of a glyph cell: 0.8 x 10 = 8 cells, along the flow
    np.testing.assert_allclose(g["tip"] - g["base"], np.tile([0, 8], (24, 1)), atol=1e-5)
    np.testing.assert_allclose(g["speed"], 2)
    half = vislab.glyphs(flow, grid=(6, 4), scale=0.8, max_speed=4)  # linear: half the speed of the longest
    np.testing.assert_allclose((half["tip"] - half["base"])[:, 1], 4, atol=1e-5)
    assert len(vislab.glyphs(np.zeros((8, 8, 2), np.float32))["speed"]) == 0  # none where the flow stands still
    with pytest.raises(ValueError, match="placement: 'hex' is not a choice"):
        vislab.glyphs(flow, placement="hex")
