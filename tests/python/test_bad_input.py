"""Bad input raises a Python exception with the command line's "<what>: <why>" text, never a crash of the
interpreter: every function walked with wrong shapes, types, empty and non-finite arrays and odd files."""
import numpy as np
import pytest

import vislab

NAN = np.full((8, 8), np.nan, np.float32)
BAD_FIELDS = [np.zeros((0, 4), np.float32), np.zeros((4,), np.float32), np.zeros((2, 2, 2, 2), np.float32),
              np.array([["a", "b"]]), np.zeros((3, 3), np.complex64)]


@pytest.mark.parametrize("field", BAD_FIELDS)
def test_2d_functions_refuse_bad_fields(field):
    for f in (vislab.filters.gaussian, vislab.filters.sobel, lambda a: vislab.filters.quantize(a, 4),
              lambda a: vislab.isolines(a, 0.5)):
        with pytest.raises((ValueError, TypeError)):
            f(field)


@pytest.mark.parametrize("field", BAD_FIELDS + [np.zeros((1, 1, 2), np.float32), np.zeros((4, 4, 3), np.float32)])
def test_vector_functions_refuse_bad_fields(field):
    for f in (lambda v: vislab.streamlines(v, "grid:2x2"), vislab.lic, vislab.glyphs):
        with pytest.raises((ValueError, TypeError)):
            f(field)


def test_non_finite_values_give_results_not_crashes():
    assert np.isnan(vislab.filters.gaussian(NAN)).all()
    assert vislab.isolines(NAN, 0.5) == []  # cells with a NaN corner give no segment
    flow = np.full((8, 8, 2), np.nan, np.float32)
    assert all(len(line) == 1 for line in vislab.streamlines(flow, "grid:2x2"))  # stopped at the seed
    v = vislab.Volume.from_numpy(np.full((4, 4, 4), np.nan, np.float32))
    img = vislab.render(v, size=(8, 8), mode="mip")
    assert np.isfinite(img).all()


def test_render_and_volumes_refuse_bad_arguments():
    v = vislab.Volume.from_numpy(np.arange(27, dtype=np.float32).reshape(3, 3, 3))
    for kwargs, match in [(dict(size=(0, 8)), "size"), (dict(size=(8, 20000)), "size"), (dict(view="+w"), "view"),
                          (dict(tf=[[0, 1, 2]]), "tf"), (dict(tf="/no/such/tf.json"), "tf.json"),
                          (dict(tf2d={"widgets": "x"}), "tf2d"), (dict(step=float("nan")), "step"),
                          (dict(azimuth=float("inf")), "azimuth"), (dict(lightDirection=(1, 2)), "lightDirection")]:
        with pytest.raises(ValueError, match=match):
            vislab.render(v, **kwargs)
    with pytest.raises(ValueError):
        vislab.Volume.from_numpy(np.zeros((0, 3, 3), np.float32))
    with pytest.raises(ValueError, match="3 x 3"):
        vislab.Volume.from_numpy(np.zeros((2, 2, 2), np.float32), direction=np.eye(2))
    with pytest.raises(ValueError, match="spacing"):
        vislab.Volume.from_numpy(np.zeros((2, 2, 2), np.float32), spacing=(0, 1, 1))
    with pytest.raises(ValueError, match="frame"):
        vislab.read_volume("builtin:ct-phantom:16", frame=-2)
    with pytest.raises(ValueError, match="run_%04d.vti: no folder /no/such"):
        vislab.read_series("/no/such/run_%04d.vti")
    with pytest.raises(ValueError, match="/no/such/volume.nii: no such file"):
        vislab.render_session({"raycaster": {"volume": "/no/such/volume.nii"}}, size=(8, 8))
