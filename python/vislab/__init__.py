"""vislab's core from Python: volumes as numpy arrays, the CPU ray caster with the lab's settings as keyword
arguments, the 2D filters, marching squares and colormaps (README: Python).

Every keyword of `render` is a row of the settings tables that also drive the lab's panels, sessions and
`vislab render`'s flags: the same names as the session keys, the same ranges and defaults
(`render_settings()` lists them). Errors are ValueError with the command line's "<what>: <why>" text.
"""
import json as _json
import os as _os
import warnings as _warnings
from dataclasses import dataclass as _dataclass

import numpy as _np

from . import _vislab
from ._vislab import (Error, Series, Volume, colormap, compare, filters, glyphs, isolines, isosurface, lic, png,
                      presets, read_mesh, read_series, smoke, streamlines, write_mesh)

__all__ = ["Camera", "Error", "Image", "Series", "Volume", "animate", "colormap", "compare", "filters", "glyphs",
           "isolines", "isosurface", "lic", "png", "presets", "read_mesh", "read_series", "read_volume", "render",
           "render_session", "render_settings", "smoke", "streamlines", "trace_ray", "visibility_histogram",
           "write_mesh"]

_NATIVE = {_np.dtype(t) for t in ("uint8", "int8", "uint16", "int16", "float32")}


class Image(_np.ndarray):
    """A float32 (H, W, 4) RGBA picture, row 0 at the top: a numpy array that Jupyter shows inline."""

    def _repr_png_(self):
        return png(_np.asarray(self))


def _from_numpy(voxels, spacing=(1.0, 1.0, 1.0), origin=(0.0, 0.0, 0.0), direction=None, order="zyx"):
    """A Volume of a 3D array indexed [z, y, x] (order="zyx", numpy's C order of a volume whose x runs fastest) or
    [x, y, z] (order="xyz", nibabel's get_fdata()). uint8, int8, uint16, int16 and float32 voxels keep their type;
    others are converted to float32 (with a warning where that is not exact). The voxels are copied into the volume."""
    a = _np.asarray(voxels)
    if order not in ("zyx", "xyz"):
        raise ValueError(f"order: {order!r} is not a choice: choose zyx or xyz")
    if a.ndim != 3:
        raise ValueError(f"voxels: expected a 3D array, got {a.ndim} dimensions")
    if order == "xyz":
        a = a.T
    if a.dtype.newbyteorder("=") in _NATIVE and not a.dtype.isnative:
        a = a.astype(a.dtype.newbyteorder("="))
    if a.dtype not in _NATIVE:
        converted = a.astype(_np.float32)
        if a.dtype.kind in "iuf" and not _np.array_equal(converted, a):
            _warnings.warn(f"voxels: {a.dtype} values converted to float32 are not all exact")
        a = converted
    a = _np.ascontiguousarray(a)
    return Volume._from_numpy(a, tuple(map(float, spacing)), tuple(map(float, origin)), direction)


Volume.from_numpy = staticmethod(_from_numpy)


def read_volume(path, frame=None, series=None, array=None, time=None):
    """Reads a volume by its format (NIfTI, NRRD, MetaImage, VTK, .npy, DICOM folders, series, builtin:NAME[:SIZE])
    as `vislab render` does. frame / time: the frame of a time series; series: a DICOM folder's Series Instance UID;
    array: a legacy .vtk file's array."""
    if series is not None and array is not None:
        raise ValueError("series: give series or array, not both")
    return _vislab._read_volume(_os.fspath(path), frame, series or array or "", time)


def _tf_text(tf, what):
    """A TF argument as `vislab render --tf` takes it: a file path, or the JSON itself."""
    if tf is None:
        return ""
    if isinstance(tf, (str, _os.PathLike)):
        return _os.fspath(tf)
    if isinstance(tf, dict):
        return _json.dumps(tf)
    key = "points" if what == "tf" else "widgets"
    return _json.dumps({key: [list(map(float, p)) for p in tf] if what == "tf" else list(tf)})


@_dataclass
class Camera:
    """A camera in ParaView's terms (world coordinates), as pvpython's view.CameraPosition and friends."""
    position: tuple
    focal_point: tuple
    view_up: tuple = (0.0, 0.0, 1.0)
    view_angle: float = 30.0
    parallel_scale: float = 0.0

    def settings(self):
        return {"cameraPosition": tuple(self.position), "focalPoint": tuple(self.focal_point),
                "viewUp": tuple(self.view_up), "viewAngle": float(self.view_angle),
                "parallelScale": float(self.parallel_scale)}


def _size(size):
    w, h = size
    return int(w), int(h)


def _settings(camera, settings):
    if camera is not None:
        settings = {**camera.settings(), **settings}
    return settings


def render(volume, tf=None, tf2d=None, size=(512, 512), camera=None, view="", **settings):
    """Renders a Volume with the CPU ray caster: a float32 (H, W, 4) Image, row 0 at the top, the same picture as
    `vislab render --out F.npy` of the same settings. tf: [[value, r, g, b, a], ...], {"points": ...}, a file or its
    JSON; tf2d: the 2D TF's widgets likewise; camera: a Camera (else the orbit rows azimuth, elevation, zoom); view:
    "+x" ... "-z" looks along a world axis. settings: the render rows (render_settings()), and mesh= a mesh file
    (PLY, STL, OBJ, VTP) in the volume's world frame composited with it (`vislab render --mesh`); surface=True with
    surfaceValue= shows the volume's iso-surface mesh the same way; labels= a segmentation file shows each label's
    surface in its label_table= colour (label=[3, 5]: those alone). Ctrl+C stops it."""
    w, h = _size(size)
    img = _vislab._render(volume, w, h, _tf_text(tf, "tf"), _tf_text(tf2d, "tf2d"), view, _settings(camera, settings))
    return img.view(Image)


def render_session(session, size=(512, 512), camera=None, view="", **settings):
    """The volume view of a lab session (a file path or the session as a dict) as `vislab render --session` draws
    it; settings override the session's."""
    w, h = _size(size)
    if isinstance(session, dict):
        text, is_text = _json.dumps(session), True
    else:
        text, is_text = _os.fspath(session), False
    return _vislab._render_session(text, is_text, w, h, view, _settings(camera, settings)).view(Image)


def animate(session, out=None, fps=25, duration=None, size=(512, 512), backend=None):
    """A session's keyframes and series frame by frame, as `vislab animate` renders them (frame k: the still of the
    session at t_k = k D / n). session: a file path or the session as a dict; out: None returns the frames as a
    float32 (n, H, W, 4) array, else "movie.mp4" / "movie.webm" / "folder/" (frame_0000.png, ...) is written and
    the frame count returned. duration: seconds (default the session's animation); backend: "cpu" or "gpu" (default
    the session's). Ctrl+C stops it between frames."""
    w, h = _size(size)
    if isinstance(session, dict):
        text, is_text = _json.dumps(session), True
    else:
        text, is_text = _os.fspath(session), False
    frames = _vislab._animate(text, is_text, w, h, int(fps), float(duration or 0.0), backend or "",
                              "" if out is None else _os.fspath(out))
    return frames


def trace_ray(volume, pixel, tf=None, size=(512, 512), camera=None, view="", **settings):
    """The ray through pixel (x, y) (column, row from the top) sample by sample, as `vislab render --trace-out
    RAY.json` records it: a dict with "samples" (t, position, value, colour, accumulation, gradient, skipped) and
    the stop reason."""
    w, h = _size(size)
    x, y = pixel
    text = _vislab._trace_ray(volume, int(x), int(y), w, h, _tf_text(tf, "tf"), view, _settings(camera, settings))
    return _json.loads(text)


def visibility_histogram(volume, tf=None, size=(512, 512), camera=None, view="", bins=256, **settings):
    """The visibility histogram of render(volume, ...) (Correa and Ma 2011), as `vislab render --visibility-histogram`
    writes it: a dict with "lo", "hi" (the TF's range), "pixels", "total" (the picture's accumulated opacity summed
    over the pixels) and "bins" (numpy: per bin, its samples' opacity times the transmittance before them, summed).
    Compositing modes."""
    w, h = _size(size)
    out = _json.loads(_vislab._visibility_histogram(volume, w, h, _tf_text(tf, "tf"), view,
                                                    _settings(camera, settings), int(bins)))
    out["bins"] = _np.asarray(out["bins"], dtype=_np.float64)
    return out


def render_settings():
    """Every keyword of render(): a dict per row with name, key (the session key), kind, default, min, max,
    choices, help and cli (the `vislab render` flag)."""
    return _vislab._render_rows() + _vislab._raycaster_rows()


def _keywords_doc(rows):
    """The rows as the docstring's list: name (range or choices; the command line's flag): help."""
    lines = []
    for r in rows:
        span = ", ".join(r["choices"]) if r["kind"] == "enum" else f"{r['min']:g}..{r['max']:g}"
        flag = f"; {r['cli']}" if r["cli"] else ""
        lines.append(f"    {r['name']} ({span}{flag}): {r['help']}")
    return "\n".join(lines)


render.__doc__ += "\n\nKeywords (the settings rows; session keys such as material=[...] set all of theirs):\n" + \
    _keywords_doc(render_settings())
smoke.Simulation.__doc__ += "\n\nKeywords:\n" + _keywords_doc(smoke.settings())
