"""vislab.smoke.Simulation against `vislab smoke` (the same solver: bit for bit) and by hand."""
import numpy as np
import pytest

import vislab


def test_scripted_run_equals_the_command_line(binary, tmp_path):
    out = tmp_path / "rho.npy"
    binary("smoke", "--dim", "48", "--steps", "60", "--time-step", "0.3", "--field", "density", "--out", out)
    sim = vislab.smoke.Simulation(dim=48, timeStep=0.3)
    sim.step(60, scripted=True)
    assert sim.steps == 60 and sim.density.shape == (48, 48)
    np.testing.assert_array_equal(sim.density, np.load(out))


def test_a_stir_sets_the_injected_density_and_pushes_along_the_drag():
    sim = vislab.smoke.Simulation(dim=32, injectedDensity=7)
    assert sim.total_density == 0 and not sim.velocity.any()
    sim.stir(10, 12, 1.0, 0.0)
    assert sim.density[12, 10] == pytest.approx(7)  # set at the cell (rows = y) before any step
    sim.step()
    v = sim.velocity
    assert v[12, 10, 0] > 0 and abs(v[12, 10, 1]) < v[12, 10, 0]  # the force ran along +x
    sim.reset()
    assert sim.total_density == 0


def test_parameters_are_the_panel_rows():
    names = {r["name"] for r in vislab.smoke.settings()}
    assert names == {"dim", "timeStep", "viscosity", "injectedDensity"}
    with pytest.raises(ValueError, match=r"viscosity: 0.5 must be in \[0, 0.1\]"):
        vislab.smoke.Simulation(viscosity=0.5)
    with pytest.raises(TypeError, match="unexpected keyword argument 'speed'"):
        vislab.smoke.Simulation(speed=1)
