"""vislab.filters, isolines and colormap against independent formulas (numpy) and their command-line twins."""
import json

import numpy as np
import pytest

import vislab

rng = np.random.default_rng(7)
FIELD = rng.random((24, 32)).astype(np.float32)  # rows = y, columns = x


def shifted(a, dy, dx):
    """a at (y + dy, x + dx), periodic: the smoke grid's borders."""
    return np.roll(a, (-dy, -dx), axis=(0, 1))


def test_gaussian_is_the_periodic_121_kernel():
    w = {-1: 1, 0: 2, 1: 1}
    expected = sum(w[dy] * w[dx] * shifted(FIELD, dy, dx) for dy in w for dx in w) / 16
    np.testing.assert_allclose(vislab.filters.gaussian(FIELD), expected, rtol=1e-6, atol=1e-7)


def test_sobel_parts_are_central_differences_smoothed_across():
    w = {-1: 1, 0: 2, 1: 1}
    gx = sum(w[d] * (shifted(FIELD, d, 1) - shifted(FIELD, d, -1)) for d in w)
    gy = sum(w[d] * (shifted(FIELD, 1, d) - shifted(FIELD, -1, d)) for d in w)
    np.testing.assert_allclose(vislab.filters.sobel(FIELD, "x"), gx, atol=1e-5)
    np.testing.assert_allclose(vislab.filters.sobel(FIELD, "y"), gy, atol=1e-5)
    np.testing.assert_allclose(vislab.filters.sobel(FIELD), np.hypot(gx, gy), atol=1e-5)
    np.testing.assert_allclose(vislab.filters.sobel(FIELD, "direction"), np.arctan2(gy, gx), atol=1e-4)
    with pytest.raises(ValueError, match="part: 'z' is not a choice"):
        vislab.filters.sobel(FIELD, "z")


def test_quantize_by_hand():
    f = np.array([[0.0, 0.25, 0.5, 1.0]], np.float32)
    # u = round(255 (x - min) / (max - min)) = 0, 64, 128, 255; q = floor(u / 2^(8 - bits))
    np.testing.assert_array_equal(vislab.filters.quantize(f, 2), [[0, 1, 2, 3]])
    np.testing.assert_array_equal(vislab.filters.quantize(f, 1), [[0, 0, 1, 1]])
    with pytest.raises(ValueError, match="bits: 3 must be 1, 2, 4 or 8"):
        vislab.filters.quantize(f, 3)


def test_filters_equal_the_command_line(binary, tmp_path):
    np.save(tmp_path / "f.npy", FIELD)
    for op, mine in [("gaussian", vislab.filters.gaussian(FIELD)), ("sobel-magnitude", vislab.filters.sobel(FIELD))]:
        binary("filter", tmp_path / "f.npy", "--op", op, "--out", tmp_path / "o.npy")
        np.testing.assert_array_equal(mine, np.load(tmp_path / "o.npy"))


def test_isolines_of_a_cone_are_circles():
    y, x = np.mgrid[0:41, 0:41]
    cone = np.hypot(x - 20.0, y - 20.0).astype(np.float32)
    lines = vislab.isolines(cone, 10.0)
    assert len(lines) == 1
    ring = lines[0]
    assert ring.shape[1] == 2 and np.array_equal(ring[0], ring[-1])  # a closed loop ends where it starts
    r = np.hypot(ring[:, 0] - 20, ring[:, 1] - 20)
    assert np.abs(r - 10).max() < 0.05  # linear interpolation along cell edges of a cone: within 1/2 % of r
    assert len(vislab.isolines(cone, [5.0, 10.0, 15.0])) == 3
    with pytest.raises(ValueError, match="decider: 'best' is not a choice"):
        vislab.isolines(cone, 10.0, decider="best")


def test_saddle_deciders_by_hand():
    # One cell with corners bl = 1, br = 0, tr = 1, tl = 0 at rho = 0.4: the midpoint decider uses the mean 0.5
    # (above rho: the high corners joined), the asymptotic one the bilinear saddle (1 * 1 - 0 * 0) / (1 + 1 - 0 - 0)
    # = 0.5 too; at rho = 0.6 both separate them. Either way two segments.
    cell = np.array([[1, 0], [0, 1]], np.float32)
    for decider in ("midpoint", "asymptotic"):
        assert len(vislab.isolines(cell, 0.4, decider=decider, segments=True)) == 2
    assert vislab.isolines(np.zeros((3, 3), np.float32), 0.5) == []


def test_isolines_equal_the_command_line(binary, tmp_path):
    np.save(tmp_path / "f.npy", FIELD)
    binary("isolines", tmp_path / "f.npy", "--count", "1", "--range", "0.5,0.5", "--out", tmp_path / "l.json")
    cli = json.loads((tmp_path / "l.json").read_text())
    segments = np.array(cli["isolines"][0]["segments"], np.float32)
    assert len(segments) > 20
    # the same segments in the same order; the JSON writes 6 significant digits
    np.testing.assert_allclose(vislab.isolines(FIELD, 0.5, segments=True), segments, rtol=1e-5, atol=1e-6)


def test_colormap_equals_the_command_line(binary, tmp_path):
    for name in ("turbo", "viridis", "grayscale"):
        binary("colormap", name, "--colors", "16", "--out", tmp_path / "c.csv")
        cli = np.loadtxt(tmp_path / "c.csv", delimiter=",")
        np.testing.assert_allclose(vislab.colormap(name, 16), cli, atol=5e-7)
    np.testing.assert_allclose(vislab.colormap("grayscale", 3), [[0, 0, 0], [0.5, 0.5, 0.5], [1, 1, 1]])
    with pytest.raises(ValueError, match="name: 'jet' is not a colormap"):
        vislab.colormap("jet")


def test_compare_by_hand_and_as_the_command_line(binary, tmp_path):
    a = np.zeros((8, 10, 3), np.uint8)
    b = a.copy()
    b[2, 3, 1] = 10  # one green channel off by 10/255
    d = vislab.compare(a, b)
    assert d["max"] == pytest.approx((0, 10 / 255, 0))
    assert d["mean"] == pytest.approx((0, 10 / 255 / 80, 0))
    mse = (10 / 255) ** 2 / (80 * 3)  # over R, G and B
    assert d["psnr"] == pytest.approx(10 * np.log10(1 / mse))
    assert d["over_1_255"] == pytest.approx(1 / 80)
    same = vislab.compare(a, a)
    assert same["psnr"] == float("inf") and same["ssim"] == 1
    pa, pb = tmp_path / "a.png", tmp_path / "b.png"
    img = rng.random((20, 24, 4)).astype(np.float32)
    other = np.clip(img + 0.02 * rng.standard_normal(img.shape), 0, 1).astype(np.float32)
    pa.write_bytes(vislab.png(img))
    pb.write_bytes(vislab.png(other))
    cli = json.loads(binary("compare", pa, pb, "--json").stdout)
    mine = vislab.compare(img, other)
    for k in ("max", "mean"):
        assert list(mine[k]) == cli[k]
    for k in ("psnr", "ssim", "over_1_255"):
        assert mine[k] == cli[k]
    with pytest.raises(ValueError, match="images"):
        vislab.compare(a, np.zeros((8, 9, 3), np.uint8))


def test_paraview_presets_by_hand_and_as_the_command_line(binary, tmp_path):
    path = tmp_path / "presets.json"
    path.write_text(json.dumps([
        {"Name": "red to blue", "ColorSpace": "RGB", "RGBPoints": [0, 1, 0, 0, 10, 0, 0, 1]},
        {"Name": "bands", "IndexedColors": [1, 1, 0, 0, 1, 1], "Annotations": ["a", "A", "b", "B"]}]))
    assert vislab.presets(str(path)) == ["red to blue", "bands"]
    # RGB space: linear between the points, sampled from the first point to the last
    np.testing.assert_allclose(vislab.colormap("red to blue", 3, preset_file=str(path)),
                               [[1, 0, 0], [0.5, 0, 0.5], [0, 0, 1]], atol=1e-6)
    assert vislab.colormap("bands", 256, preset_file=str(path)).tolist() == [[1, 1, 0], [0, 1, 1]]  # its own colours
    binary("colormap", "--preset-file", path, "--name", "red to blue", "--colors", "16", "--out", tmp_path / "c.csv")
    np.testing.assert_allclose(vislab.colormap("red to blue", 16, preset_file=str(path)),
                               np.loadtxt(tmp_path / "c.csv", delimiter=","), atol=5e-7)
    with pytest.raises(ValueError, match="green"):
        vislab.colormap("green", preset_file=str(path))
