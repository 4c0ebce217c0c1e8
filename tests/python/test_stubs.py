"""The type stubs and docstrings the build writes from the settings rows: every row a keyword, with its type,
choices and default, and its range in the docstring."""
import ast
import math
import os

import pytest

from conftest import BUILD

import vislab

STUBS = os.path.join(BUILD, "python", "vislab")


def function(tree, name):
    return next(n for n in ast.walk(tree) if isinstance(n, ast.FunctionDef) and n.name == name)


def test_render_stub_has_every_row():
    tree = ast.parse(open(os.path.join(STUBS, "__init__.pyi")).read())
    rows = vislab.render_settings()
    for fname in ("render", "render_session", "trace_ray"):
        f = function(tree, fname)
        keywords = {a.arg: (a, d) for a, d in zip(f.args.kwonlyargs, f.args.kw_defaults)}
        array_keys = {r["key"] for r in rows if r["index"] >= 0}
        assert set(keywords) == {r["name"] for r in rows} | array_keys
        for r in rows:
            arg, default = keywords[r["name"]]
            text = ast.unparse(arg.annotation)
            if r["kind"] == "enum":
                assert text == "Literal[" + ", ".join(repr(c) for c in r["choices"]) + "]"
            else:
                assert text == {"bool": "bool", "int": "int", "float": "float", "vec3": "tuple[float, float, float]",
                                "vec4": "tuple[float, float, float, float]"}[r["kind"]]
            if isinstance(default, ast.Constant) and default.value is Ellipsis:
                assert math.isnan(r["default"])  # the iso value: set from the data
                continue
            value = ast.literal_eval(default)
            assert value == pytest.approx(r["default"], rel=1e-6) if r["kind"] not in ("enum", "bool") \
                else value == r["default"]


def test_docstrings_name_every_row_with_its_range():
    for r in vislab.render_settings():
        span = ", ".join(r["choices"]) if r["kind"] == "enum" else f"{r['min']:g}..{r['max']:g}"
        assert f"{r['name']} ({span}" in vislab.render.__doc__
    assert "viscosity (0..0.1)" in vislab.smoke.Simulation.__doc__


def test_smoke_stub_has_the_panel_rows():
    tree = ast.parse(open(os.path.join(STUBS, "smoke.pyi")).read())
    init = function(tree, "__init__")
    assert [a.arg for a in init.args.kwonlyargs] == [r["name"] for r in vislab.smoke.settings()]
