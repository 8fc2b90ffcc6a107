"""The thermistor and the drag rig from Python, against eq (1)-(4)'s steady heat balance and
the potential flow past a sphere."""

import math

import numpy as np
import pytest

import snookie


def balance_temperature(t, speed, water):
    """T with I² R(T) = (A + B |v|^n)(T - T_inf), R = R0 exp(β (1/T0 - 1/T)), by bisection."""
    g = t.A + t.B * abs(speed) ** t.n

    def f(T):
        return t.current**2 * t.R0 * math.exp(t.beta * (1 / t.T0 - 1 / T)) - g * (T - water)

    lo, hi = water, water + 100.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if f(lo) * f(mid) <= 0:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


@pytest.mark.parametrize("speed", [0.0, 0.01, 0.1, 0.5])
def test_steady_state_balances_heat(speed):
    t = snookie.Thermistor()
    s = snookie.thermistor_steady_state(t, speed)
    T = balance_temperature(t, speed, 293.15)
    assert s.temperature == pytest.approx(T, abs=1e-9)
    assert s.voltage == pytest.approx(t.current * s.resistance, rel=1e-12)
    assert s.resistance == pytest.approx(t.R0 * math.exp(t.beta * (1 / t.T0 - 1 / T)), rel=1e-9)
    # The flow cools the thermistor, whose resistance (an NTC, β < 0) then rises: U grows.
    if speed > 0:
        assert s.voltage > snookie.thermistor_steady_state(t, 0.0).voltage


def test_bad_constants_raise_input_error():
    t = snookie.Thermistor()
    t.A = -1.0
    with pytest.raises(snookie.InputError) as caught:
        snookie.thermistor_steady_state(t, 0.1)
    assert caught.value.key == "A"


def test_drag_rig_starts_in_the_sphere_flow():
    rig = snookie.DragRig()
    rig.sensors = [snookie.RigSensor("equator")]  # polar 90°, facing the cylinder
    trace = snookie.run_drag_rig(rig)
    time, voltage, speed = trace["time"], trace["voltage"], trace["speed"]
    assert voltage.shape == (1, time.size) == speed.shape
    assert time[0] == pytest.approx(-rig.half_window)
    # Far from the cylinder the flow at the equator of a sphere in potential flow is 1.5 V.
    assert abs(speed[0, 0]) == pytest.approx(1.5 * rig.speed, rel=0.02)
    # The thermistor starts at its steady state for that flow.
    start = snookie.thermistor_steady_state(snookie.Thermistor(), speed[0, 0])
    assert voltage[0, 0] == pytest.approx(start.voltage, abs=1e-9)
    # Passing the cylinder changes the voltage by millivolts, most near the closest approach.
    change = voltage[0] - voltage[0, 0]
    assert np.max(np.abs(change)) > 1e-4
    assert abs(time[np.argmax(np.abs(change))]) < 1.5
