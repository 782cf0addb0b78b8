"""A guidance law written in Python flies the rigid body as the built-in law does.

The law here is eqs. (16)-(17) on Table 3 as read from its CSV file with numpy, so a run
flown with it must reproduce the built-in run 11: nothing but floating-point rounding apart.
"""

from __future__ import annotations

import numpy
import pytest

import vtolsim
from conftest import ROOT


def table3_law():
    table = numpy.loadtxt(ROOT / "tables" / "table3_stored_guidance.csv", delimiter=",", skiprows=1)
    x, zn, vxcn, vzcn, cvx, cvz = table.T

    def law(state: dict) -> tuple[float, float]:
        # On what the navigation system measures, as the built-in law flies (z down = -h).
        at, dz = state["x_nav_m"], -state["h_nav_m"] - numpy.interp(state["x_nav_m"], x, zn)
        return (numpy.interp(at, x, vxcn) - numpy.interp(at, x, cvx) * dz,
                numpy.interp(at, x, vzcn) - numpy.interp(at, x, cvz) * dz)

    return law


def test_table3_in_python_reproduces_run11(run11):
    built_in = vtolsim.run(run11)
    ours = vtolsim.run(run11, guidance=table3_law())
    assert ours.status == built_in.status == "reached-stop"
    assert ours.steps == built_in.steps
    for key, value in built_in.terminal.items():
        assert ours.terminal[key] == pytest.approx(value, abs=1e-9), key
    for name, column in built_in.log.items():
        if name != "phase":
            numpy.testing.assert_allclose(ours.log[name], column, rtol=0, atol=1e-9, err_msg=name)


def test_a_law_that_returns_none_leaves_the_guidance_flying(run11):
    assert vtolsim.run(run11, guidance=lambda state: None).summary == vtolsim.run(run11).summary


def test_another_law_flies_otherwise(run11):
    # Twice Table 3's gains: the altitude error of run 11 closes faster.
    law = table3_law()

    def stiffer(state):
        vxc, vzc = law(state)
        nominal_vzc = law({**state, "h_nav_m": state["hn_m"]})[1]
        return vxc, nominal_vzc + 2 * (vzc - nominal_vzc)

    assert abs(vtolsim.run(run11, guidance=stiffer).terminal["dh_m"]) < abs(vtolsim.run(run11).terminal["dh_m"])


def test_the_step_wise_simulation_flies_the_same_steps(run11):
    built_in = vtolsim.run(run11).log
    law = table3_law()
    sim = vtolsim.Simulation(run11)
    for i in range(3000):
        state = sim.state
        for name in ("x_m", "h_m", "vx_mps", "vz_mps", "theta_deg", "dc_cm", "de_cm"):
            assert state[name] == pytest.approx(built_in[name][i], abs=1e-9), (i, name)
        assert sim.step(*law(state))
    assert sim.steps == 3000 and sim.t_s == pytest.approx(30.0)
    assert sim.fault is None


def test_a_command_beyond_the_vehicles_limits_flies_as_the_limit(run11):
    # V_xc is bounded at 72 m/s by the vehicle file's [commands]; the log shows what flew.
    result = vtolsim.run(run11.replace(sim={"max_time_s": 2.0}), guidance=lambda state: (1000.0, 0.0))
    numpy.testing.assert_array_equal(result.log["vxc_mps"], 72.0)
    numpy.testing.assert_array_equal(result.log["vzc_mps"], 0.0)
    # On the limit at every step tried: those flown and the last, where the helicopter left
    # the envelope and the run ended.
    assert result.summary["limits"]["vxc_max_s"] == pytest.approx((result.steps + 1) * 0.01)


def test_a_command_flown_step_by_step_is_the_same_as_by_a_law(run11):
    law = lambda state: (state["vxc_mps"] + 1.0, state["vzc_mps"])  # noqa: E731
    by_law = vtolsim.run(run11.replace(sim={"max_time_s": 5.0}), guidance=law).log
    sim = vtolsim.Simulation(run11)
    for i in range(500):
        assert sim.state["x_m"] == by_law["x_m"][i]
        sim.step(*law(sim.state))


def test_half_a_command_is_refused(run11):
    with pytest.raises(ValueError, match="both vxc and vzc"):
        vtolsim.Simulation(run11).step(vxc=20.0)


def test_an_exception_in_the_law_reaches_the_caller(run11):
    def broken(state):
        raise ZeroDivisionError("the law's own bug")

    with pytest.raises(ZeroDivisionError, match="the law's own bug"):
        vtolsim.run(run11, guidance=broken)
