"""examples/python.ipynb executed headless (nbconvert's kernel), as a user runs it: no cell fails, the renders show
inline as PNG, and the pictures README shows are written."""
import base64
import os
import struct

from conftest import BUILD, ensure

ROOT = os.path.join(os.path.dirname(__file__), "..", "..")


def png_size(data):
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">II", data[16:24])


def test_example_notebook_runs(tmp_path, monkeypatch):
    ensure("ipykernel", "python3-ipykernel")
    nbformat = ensure("nbformat", "python3-nbformat")
    nbconvert = ensure("nbconvert", "python3-nbconvert")
    monkeypatch.setenv("PYTHONPATH", os.path.abspath(os.path.join(BUILD, "python")))
    monkeypatch.setenv("VISLAB_FIGURES", str(tmp_path))
    nb = nbformat.read(os.path.join(ROOT, "examples", "python.ipynb"), as_version=4)
    nbconvert.preprocessors.ExecutePreprocessor(timeout=300, kernel_name="python3").preprocess(
        nb, {"metadata": {"path": str(tmp_path)}})
    outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs]
    assert not [o for o in outputs if o.output_type == "error"]
    shown = [png_size(base64.b64decode(o.data["image/png"])) for o in outputs if "image/png" in o.get("data", {})]
    assert shown == [(256, 256), (800, 200), (256, 256), (384, 128)]  # MIP, the sweep, the torus, the 2D fields
    assert png_size((tmp_path / "python_sweep.png").read_bytes()) == (800, 200)
    assert png_size((tmp_path / "python_torus.png").read_bytes()) == (256, 256)
