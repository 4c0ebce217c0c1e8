#!/usr/bin/python3
"""Writes vislab/__init__.pyi beside the built module: python/make_stubs.py BUILD/python/vislab

The keyword arguments of render, render_session and trace_ray, and smoke.Simulation's, are written from the settings
rows themselves (vislab.render_settings(), vislab.smoke.settings()): the names, types, defaults, ranges and help
texts of `vislab render --help` and the panels' tooltips. Run by the build after the module links."""
import math
import os
import sys

PYTHON_TYPES = {"bool": "bool", "int": "int", "float": "float", "vec3": "tuple[float, float, float]",
                "vec4": "tuple[float, float, float, float]"}


FILTERS_STUB = """# Written by python/make_stubs.py: do not edit.
from typing import Literal

import numpy as np

def gaussian(field: np.ndarray) -> np.ndarray: ...
def sobel(field: np.ndarray, part: Literal["x", "y", "magnitude", "direction"] = ...) -> np.ndarray: ...
def quantize(field: np.ndarray, bits: Literal[1, 2, 4, 8]) -> np.ndarray: ...
"""


def annotation(row):
    if row["kind"] == "enum":
        return "Literal[" + ", ".join(repr(c) for c in row["choices"]) + "]"
    return PYTHON_TYPES[row["kind"]]


def short(x):
    """A float32 setting as its shortest text (0.1, not 0.10000000149011612)."""
    return float(f"{x:.7g}") if isinstance(x, float) else x


def default(row):
    d = row["default"]
    if isinstance(d, float) and math.isnan(d):
        return "..."  # set from the data (the iso value: the middle of the value range)
    return repr(tuple(map(short, d)) if isinstance(d, tuple) else short(d))


def keyword_lines(rows):
    """One keyword per row, and one per array-valued session key (material=[...]) for all of its rows at once."""
    lines, keys = [], {}
    for r in rows:
        lines.append(f"    {r['name']}: {annotation(r)} = {default(r)},")
        if r["index"] >= 0:
            keys.setdefault(r["key"], []).append(r)
    for key in keys:
        lines.append(f"    {key}: Sequence[float] = ...,")
    return lines


def doc_lines(rows, indent="    "):
    out = []
    for r in rows:
        rng = ", ".join(r["choices"]) if r["kind"] == "enum" else f"{r['min']:g}..{r['max']:g}"
        flag = f"; `{r['cli']}`" if r["cli"] else ""
        out.append(f"{indent}{r['name']} ({rng}{flag}): {r['help']}")
    return out


def main():
    folder = sys.argv[1]
    sys.path.insert(0, os.path.dirname(folder))
    import vislab
    rows = vislab.render_settings()
    kw = "\n".join(keyword_lines(rows))
    docs = "\n".join(doc_lines(rows, "    "))
    smoke_rows = vislab.smoke.settings()
    smoke_kw = "\n".join("        " + line.strip() for line in keyword_lines(smoke_rows))
    text = f'''# Written by python/make_stubs.py from the settings rows: do not edit.
from os import PathLike
from typing import Any, Literal, Sequence

import numpy as np

from . import filters as filters, smoke as smoke

class Error(ValueError): ...

class Image(np.ndarray):
    def _repr_png_(self) -> bytes: ...

class Volume:
    voxels: np.ndarray
    dims: tuple[int, int, int]
    shape: tuple[int, int, int]
    type: str
    range: tuple[float, float]
    affine: np.ndarray
    spacing: tuple[float, float, float]
    origin: tuple[float, float, float]
    direction: np.ndarray
    orientation: str
    anatomical: bool
    array_name: str
    arrays: list[str]
    warnings: list[str]
    @staticmethod
    def from_numpy(voxels: np.ndarray, spacing: Sequence[float] = ..., origin: Sequence[float] = ...,
                   direction: np.ndarray | None = ..., order: Literal["zyx", "xyz"] = ...) -> Volume: ...
    def write(self, path: str) -> None: ...
    def release_scene(self) -> None: ...

class Camera:
    position: tuple[float, float, float]
    focal_point: tuple[float, float, float]
    view_up: tuple[float, float, float]
    view_angle: float
    parallel_scale: float
    def __init__(self, position: Sequence[float], focal_point: Sequence[float], view_up: Sequence[float] = ...,
                 view_angle: float = ..., parallel_scale: float = ...) -> None: ...

class Series:
    times: list[float]
    time_unit: str
    files: list[str]
    def __len__(self) -> int: ...
    def __getitem__(self, k: int) -> Volume: ...
    def frame_at(self, time: float) -> int: ...
    def value_range(self) -> tuple[float, float]: ...
    def histogram(self, bins: int = ...) -> tuple[np.ndarray, float, float]: ...

def read_series(spec: str) -> Series: ...

def read_volume(path: str | PathLike, frame: int | None = ..., series: str | None = ..., array: str | None = ...,
                time: float | None = ...) -> Volume: ...

def render(
    volume: Volume,
    tf: Any = ...,
    tf2d: Any = ...,
    size: tuple[int, int] = ...,
    camera: Camera | None = ...,
    view: str = ...,
    *,
{kw}
) -> Image:
    """Renders a Volume with the CPU ray caster. The keywords, the rows of `vislab render`:
{docs}
    """

def render_session(
    session: str | PathLike | dict,
    size: tuple[int, int] = ...,
    camera: Camera | None = ...,
    view: str = ...,
    *,
{kw}
) -> Image: ...

def trace_ray(
    volume: Volume,
    pixel: tuple[int, int],
    tf: Any = ...,
    size: tuple[int, int] = ...,
    camera: Camera | None = ...,
    view: str = ...,
    *,
{kw}
) -> dict: ...

def render_settings() -> list[dict]: ...
def animate(session: str | PathLike | dict, out: str | PathLike | None = ..., fps: int = ..., duration: float | None = ...,
            size: tuple[int, int] = ..., backend: Literal["cpu", "gpu"] | None = ...) -> np.ndarray | int: ...
def isolines(field: np.ndarray, levels: float | Sequence[float], decider: Literal["midpoint", "asymptotic"] = ...,
             interp: Literal["none", "linear"] = ..., periodic: bool = ..., segments: bool = ...) -> list: ...
def isosurface(volume: Volume, values: float | Sequence[float], normals: Literal["gradient", "face", "none"] = ...,
               smooth: int = ..., largest_component: bool = ..., decimate: float = ...) -> dict: ...
def read_mesh(path: str) -> dict: ...
def write_mesh(path: str, mesh: dict) -> None: ...
def colormap(name: str, n: int = ..., preset_file: str = ...) -> np.ndarray: ...
def presets(preset_file: str) -> list[str]: ...
def png(image: np.ndarray) -> bytes: ...
def compare(a: np.ndarray, b: np.ndarray) -> dict: ...
def streamlines(field: np.ndarray, seeds: np.ndarray | str, integrator: Literal["euler", "rk2", "rk4", "rk45"] = ...,
                step: float = ..., unit: Literal["length", "time"] = ..., max_length: float = ..., max_steps: int = ...,
                terminal_speed: float = ..., direction: Literal["forward", "backward", "both"] = ...,
                periodic: bool = ..., tolerance: float = ...) -> list[np.ndarray]: ...
def glyphs(field: np.ndarray, grid: tuple[int, int] = ..., placement: Literal["grid", "jitter", "poisson"] = ...,
           length: Literal["linear", "log", "clamped", "fixed"] = ..., scale: float = ..., clamp_at: float = ...,
           seed: int = ..., periodic: bool = ..., max_speed: float | None = ...) -> dict: ...
def lic(field: np.ndarray, length: float = ..., step: float = ..., seed: int = ..., periodic: bool = ...,
        ripple: float = ..., phase: float = ...) -> np.ndarray: ...
'''
    with open(os.path.join(folder, "__init__.pyi"), "w") as f:
        f.write(text)
    smoke_stub = f'''# Written by python/make_stubs.py from the settings rows: do not edit.
import numpy as np

class Simulation:
    density: np.ndarray
    velocity: np.ndarray
    steps: int
    dim: int
    total_density: float
    def __init__(
        self,
        *,
{smoke_kw}
    ) -> None: ...
    def step(self, n: int = ..., scripted: bool = ...) -> None: ...
    def stir(self, x: int, y: int, dx: float, dy: float) -> None: ...
    def reset(self) -> None: ...
    def set(self, **settings: object) -> None: ...

def settings() -> list[dict]: ...
'''
    with open(os.path.join(folder, "smoke.pyi"), "w") as f:
        f.write(smoke_stub)
    with open(os.path.join(folder, "filters.pyi"), "w") as f:
        f.write(FILTERS_STUB)


if __name__ == "__main__":
    main()
