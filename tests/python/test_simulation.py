"""snookie.Simulation from Python: live views of C++ memory, runs equal to the C++ tool's, the
controller callback, set points and the outcome."""

import csv
import gc
import json
import math
import os
import subprocess

import numpy as np
import pytest

import snookie


def fig9(worlds, duration=None):
    overrides = {} if duration is None else {"simulation.duration": duration}
    return snookie.World.load(str(worlds / "fig9_wall45.yaml"), overrides=overrides)


def test_views_alias_the_simulation_and_change_in_place(worlds):
    sim = snookie.Simulation(fig9(worlds))
    position, voltage = sim.position, sim.sensor_voltage
    assert position.shape == (3,) and voltage.shape == (8,)
    assert not position.flags.writeable and not position.flags.owndata
    assert np.shares_memory(position, sim.position)  # two views, one memory
    before = position.copy()
    sim.step(500)
    assert position[0] > before[0] + 0.04  # cruising at 0.1 m/s for 0.5 s
    state = sim.state()
    np.testing.assert_array_equal(position, state.position)
    np.testing.assert_array_equal(sim.velocity, state.velocity)
    q = sim.orientation_xyzw
    np.testing.assert_array_equal([q[3], q[0], q[1], q[2]], state.orientation)
    assert sim.thrust.shape == (6,) and sim.filtered_voltage.shape == (8,)
    with pytest.raises(ValueError):
        position[0] = 1.0  # read-only


def test_a_view_outlives_the_python_simulation(worlds):
    sim = snookie.Simulation(fig9(worlds))
    sim.step(100)
    voltage = sim.sensor_voltage
    expected = voltage.copy()
    del sim
    gc.collect()
    np.testing.assert_array_equal(voltage, expected)  # the view keeps the simulation alive
    owner = voltage.base
    assert isinstance(owner, snookie.Simulation)
    owner.step(100)  # and it is the live one: stepping it moves the old view
    assert not np.array_equal(voltage, expected)


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, values = rows[0], np.array(rows[1:], dtype=float)
    return {name: values[:, i] for i, name in enumerate(header)}


def test_a_run_equals_the_cli_run_row_for_row(worlds, tmp_path):
    world = str(worlds / "fig9_wall45.yaml")
    out = tmp_path / "cli"
    subprocess.run([os.environ["SNOOKIE_CLI"], "-q", "run", world, "-o", str(out),
                    "--set", "output.record_interval=0.05"], check=True)
    cli = read_csv(out / "trajectory.csv")
    sim = snookie.Simulation(snookie.World.load(world), record_interval=0.05)
    outcome = sim.run()
    ours = sim.trajectory()
    assert list(ours) == list(cli)  # the same columns, in the same order
    assert ours["t_s"].size == cli["t_s"].size
    for name, column in cli.items():
        # The file holds 9-10 significant digits, thrusts and filtered voltages 6.
        rtol = 1e-5 if name.startswith(("thrust_", "Uhp_")) else 1e-8
        np.testing.assert_allclose(ours[name], column, rtol=rtol, atol=1e-12, err_msg=name)
    summary = json.loads((out / "summary.json").read_text())
    assert outcome.result.label == summary["outcome"]
    assert outcome.min_clearance == pytest.approx(summary["min_clearance_m"], rel=1e-12)
    detections = [e for e in outcome.events if e.phase == snookie.Phase.REVERSE]
    assert detections[0].time == pytest.approx(summary["avoidance"]["events"][0]["time_s"])
    sim.write_run_folder(str(tmp_path / "py"))
    np.testing.assert_allclose(read_csv(tmp_path / "py" / "trajectory.csv")["x_m"], cli["x_m"])


def test_a_python_controller_runs_at_the_control_rate(worlds):
    # Zero commands from Python against an open-loop schedule of zero thrust in C++: the same
    # coasting hull, called once per 10 ms tick.
    text = (
        "vehicle: {file: vehicles/snookie.yaml}\n"
        "start: {position: [0, 0, -2], velocity: [0.1, 0, 0]}\n"
        "simulation: {duration: 2, dt: 0.001}\n"
    )
    calls = []

    def controller(inp):
        calls.append((inp.time, inp.imu.depth, inp.sensor_voltages.size))
        return [0.0] * 6

    world = snookie.World.from_yaml(text, base_dir=str(worlds))
    ours = snookie.Simulation(world, controller=controller, control_rate=100)
    ours.run()
    schedule = snookie.World.from_yaml(
        text + "schedule:\n  - {t: 0, thrusters: [0, 0, 0, 0, 0, 0]}\n", base_dir=str(worlds))
    theirs = snookie.Simulation(schedule)
    theirs.run()
    assert len(calls) == 200
    assert calls[1][0] == pytest.approx(0.01)
    assert calls[0][1] == pytest.approx(2.0) and calls[0][2] == 8
    np.testing.assert_allclose(ours.position, theirs.position, rtol=0, atol=1e-12)
    assert 0 < ours.velocity[0] < 0.1  # drag slows the coasting hull


def test_a_step_pool_steps_like_the_simulations_themselves(worlds):
    world = fig9(worlds, duration=0.5)
    pooled = [snookie.Simulation(world) for _ in range(3)]
    alone = [snookie.Simulation(world) for _ in range(3)]
    pool = snookie.StepPool(2)
    assert pool.step(pooled, 200) == [200, 200, 200]
    assert pool.step(pooled, 1000) == [300, 300, 300]  # to the end, and no further
    for sim in alone:
        sim.run()
    for a, b in zip(pooled, alone):
        np.testing.assert_array_equal(a.position, b.position)
    assert pool.step([], 5) == []
    with pytest.raises(ValueError):
        pool.step([None], 1)


def test_a_controller_that_raises_in_a_pool_raises_from_it(worlds):
    def controller(inp):
        raise RuntimeError("boom")

    world = snookie.World.from_yaml("vehicle: {file: vehicles/snookie.yaml}\n",
                                    base_dir=str(worlds))
    sims = [snookie.Simulation(world), snookie.Simulation(world, controller=controller)]
    with pytest.raises(RuntimeError, match="boom"):
        snookie.StepPool(2).step(sims, 10)


def test_a_controller_that_raises_stops_the_step(worlds):
    def controller(inp):
        raise RuntimeError("boom")

    world = snookie.World.from_yaml("vehicle: {file: vehicles/snookie.yaml}\n",
                                    base_dir=str(worlds))
    sim = snookie.Simulation(world, controller=controller)
    with pytest.raises(RuntimeError, match="boom"):
        sim.step(10)


def test_set_points_steer_the_autopilot(worlds):
    sim = snookie.Simulation(fig9(worlds, duration=40), avoidance=False)
    sp = sim.set_points
    sp.bearing = 1.0
    sim.set_points = sp
    sim.run_for(30)
    assert sim.set_points.bearing == 1.0
    assert sim.state().yaw == pytest.approx(1.0, abs=0.02)


def test_options_out_of_range_raise_input_error(worlds):
    with pytest.raises(snookie.InputError) as caught:
        snookie.Simulation(fig9(worlds), dt=-1.0)
    assert caught.value.file == "<options>"
    with pytest.raises(snookie.InputError) as caught:
        snookie.Simulation(fig9(worlds), sensor_integrator="euler")
    assert caught.value.key == "sensor_integrator"


def test_step_counts_and_stops_at_the_end(worlds):
    sim = snookie.Simulation(fig9(worlds, duration=0.05))
    assert sim.step(10) == 10 and sim.step_count == 10
    assert sim.step(1000) == 40
    assert sim.done and sim.step(1) == 0
    assert sim.time == pytest.approx(0.05)
    assert sim.outcome.result == snookie.Result.OK
    assert math.isfinite(sim.outcome.min_clearance)
