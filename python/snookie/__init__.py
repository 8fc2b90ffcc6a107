"""snookie: a simulator of the lateral-line underwater vehicle Snookie.

Load a world, run it, and read the vehicle's state and its flow sensors as NumPy arrays::

    import snookie
    world = snookie.World.load("worlds/fig9_wall45.yaml", overrides={"simulation.duration": 20})
    sim = snookie.Simulation(world)
    voltages = sim.sensor_voltage        # a live, read-only view: it changes as sim steps
    outcome = sim.run()
    print(outcome.result.label, outcome.min_clearance)
    columns = sim.trajectory()           # the columns of trajectory.csv as arrays

The classes mirror the C++ API (include/snookie); docs/python.md describes them.
``snookie.env`` holds the Gymnasium-style environments (AvoidanceEnv, VectorEnv).
"""

from ._snookie import (
    AvoidanceEvent,
    Contact,
    ControllerInput,
    DragRig,
    FieldSpec,
    Imu,
    InputError,
    Outcome,
    Phase,
    Result,
    RigSensor,
    SetPoints,
    Simulation,
    State,
    SteadyState,
    StepPool,
    Thermistor,
    ThrusterCommands,
    VehicleInfo,
    World,
    __version__,
    cylinder_offset_for_sensor_gap,
    run_drag_rig,
    thermistor_steady_state,
)

__all__ = [
    "AvoidanceEvent",
    "Contact",
    "ControllerInput",
    "DragRig",
    "FieldSpec",
    "Imu",
    "InputError",
    "Outcome",
    "Phase",
    "Result",
    "RigSensor",
    "SetPoints",
    "Simulation",
    "State",
    "SteadyState",
    "StepPool",
    "Thermistor",
    "ThrusterCommands",
    "VehicleInfo",
    "World",
    "__version__",
    "cylinder_offset_for_sensor_gap",
    "run_drag_rig",
    "thermistor_steady_state",
]
