"""Type stubs of snookie's extension module (python/src/module.cc). SI units throughout."""

from typing import Any, Callable, Mapping, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str

Vec3 = list[float]
OverrideValue = Union[str, bool, int, float, Sequence["OverrideValue"]]

class InputError(ValueError):
    """Bad input: a malformed world or vehicle file, an override, or an option out of range."""

    file: str  # the file, or the input's source ("<options>", "<string>")
    line: int  # 1-based; 0 when unknown
    column: int  # 1-based; 0 when unknown
    key: str  # the dotted key path ("obstacles[2].radius")
    message: str  # what was expected, without the location

class Result:
    """How a run ended (or stands so far); a pybind11 enum."""

    OK: Result
    COLLISION: Result
    DIVERGED: Result
    REACHED: Result
    TIMEOUT: Result
    @property
    def name(self) -> str: ...
    @property
    def value(self) -> int: ...
    @property
    def label(self) -> str:
        """'ok', 'collision', 'diverged', 'reached' or 'timeout', as summary.json has it."""

class Phase:
    """Phase of the wall-avoidance manoeuvre (paper §VI); a pybind11 enum."""

    CRUISE: Phase
    REVERSE: Phase
    TURN: Phase
    @property
    def name(self) -> str: ...
    @property
    def value(self) -> int: ...

class SetPoints:
    """The autopilot's set points (paper §V-D)."""

    speed: float  # forward speed [m/s]
    depth: float  # [m]
    bearing: float  # heading [rad]
    pitch: float  # [rad]
    def __init__(
        self, speed: float = 0.1, depth: float = 0.0, bearing: float = 0.0, pitch: float = 0.0
    ) -> None: ...

class Imu:
    """An IMU reading; angles compose as R_WB = Rz(yaw) Ry(pitch) Rx(roll)."""

    depth: float  # of the centre of gravity, -z [m]
    roll: float  # [rad]
    pitch: float  # positive nose down [rad]
    yaw: float  # heading from +x towards +y [rad]
    p: float  # body rates [rad/s]
    q: float
    r: float

class ControllerInput:
    """What a controller sees at its tick."""

    time: float  # [s]
    imu: Imu
    sensor_voltages: npt.NDArray[np.float64]  # U per sensor, vehicle-file order [V] (a copy)

class State:
    """The body frame's state at one time (a copy)."""

    time: float  # [s]
    position: Vec3  # centre of gravity, world frame [m]
    orientation: list[float]  # body to world, (w, x, y, z)
    roll: float  # [rad]
    pitch: float
    yaw: float
    velocity: Vec3  # body frame [m/s]
    angular_velocity: Vec3  # body frame [rad/s]

class Contact:
    obstacle: str  # the obstacle's name
    obstacle_index: int
    time: float  # [s]
    point: Vec3  # on the obstacle, world frame [m]
    depth: float  # penetration [m]

class AvoidanceEvent:
    """A transition of the avoidance state machine; the first REVERSE is the wall detection."""

    time: float  # [s]
    phase: Phase  # the phase entered
    position: Vec3  # world frame [m]
    estimated_direction: Vec3  # at a detection: unit, world axes
    true_direction: Vec3  # to the nearest obstacle in range; zero when none
    angle_error: float  # [rad]
    desired_bearing: float  # [rad]
    obstacle_distance: float  # nose centre to the nearest obstacle in range [m]; inf when none

class Outcome:
    """How a run ended: the collision outcome and its metrics."""

    result: Result
    first_contact: Optional[Contact]
    contact_steps: int
    min_clearance: float  # [m]; inf without obstacles
    events: list[AvoidanceEvent]
    stop_point: Optional[Vec3]  # [m]
    path_to_detection: float  # [m]
    path_detection_to_stop: float  # [m]
    diverged_reason: str
    time: float  # simulated [s]
    distance_travelled: float  # [m]
    max_speed: float  # [m/s]
    goal_time: Optional[float]  # [s]

class VehicleInfo:
    name: str
    radius: float  # hull and nose radius [m]
    length: float  # [m]
    mass: float  # [kg]
    volume: float  # [m³]
    thrusters: list[str]  # in command order
    max_thrust: list[float]  # per thruster [N]
    sensors: list[str]  # in voltage order

class World:
    """A world: water, vehicle, start and obstacles (docs/world-format.md). copy.copy() it."""

    def __init__(self) -> None:
        """Open water with the built-in Snookie at rest at the origin."""
    @staticmethod
    def load(path: str, overrides: Mapping[str, OverrideValue] = ...) -> World:
        """A world file, with `overrides` (key path -> value) set over its values in order.

        Raises InputError (file, line, column, key)."""
    @staticmethod
    def from_yaml(
        yaml: str,
        name: str = "<string>",
        base_dir: str = ".",
        overrides: Mapping[str, OverrideValue] = ...,
    ) -> World:
        """A world from YAML text; `name` stands for the file in messages. Raises InputError."""
    def resolved_yaml(self) -> str:
        """The world with every default written out (it loads back to the same world)."""
    @property
    def file(self) -> str: ...
    @property
    def vehicle(self) -> VehicleInfo: ...
    @property
    def duration(self) -> float: ...
    @property
    def dt(self) -> float: ...
    @property
    def control_rate(self) -> float:
        """The controller's rate [Hz]."""
    @property
    def autopilot(self) -> bool:
        """Whether the world flies a mission (else its open-loop schedule, if any)."""
    @property
    def obstacle_names(self) -> list[str]: ...
    def add_wall(self, name: str, point: Vec3, normal: Vec3) -> World: ...
    def add_sphere(self, name: str, center: Vec3, radius: float) -> World: ...
    def add_cylinder(
        self, name: str, center: Vec3, axis: Vec3, radius: float, length: float
    ) -> World: ...
    def add_yaml(self, obstacle: str, base_dir: str = ".") -> World:
        """An obstacle from its YAML map, as in a world file's `obstacles` list."""

class Simulation:
    """One run of a World.

    The state and sensor properties are read-only NumPy views of the simulation's memory: they
    change in place as it steps, and keep it alive however long they are referenced."""

    def __init__(
        self,
        world: World,
        *,
        duration: Optional[float] = None,
        dt: Optional[float] = None,
        stop_on_contact: Optional[bool] = None,
        sensor_integrator: Optional[str] = None,
        record_interval: Optional[float] = None,
        set_points: Optional[SetPoints] = None,
        avoidance: Optional[bool] = None,
        control_rate: Optional[float] = None,
        controller: Union[
            ThrusterCommands, Callable[[ControllerInput], Sequence[float]], None
        ] = None,
    ) -> None:
        """Copies the world; options override its values. `controller` replaces the autopilot:
        ThrusterCommands (fast: the simulation reads what Python wrote into them) or a callable
        returning one command per thruster in [-1, 1] at each tick (slow: Python at every
        tick). Raises InputError."""
    def step(self, n: int = 1) -> int:
        """Up to n physics steps, without the GIL; returns how many were made (fewer at the
        run's end)."""
    def run(self) -> Outcome:
        """Steps to the end of the run."""
    def run_for(self, seconds: float) -> None: ...
    @property
    def done(self) -> bool: ...
    @property
    def time(self) -> float: ...
    @property
    def step_count(self) -> int: ...
    @property
    def dt(self) -> float: ...
    @property
    def duration(self) -> float: ...
    @property
    def outcome(self) -> Outcome:
        """The outcome so far (a copy; final once done)."""
    @property
    def phase(self) -> Phase: ...
    @property
    def result(self) -> Result:
        """The outcome's result so far (without copying the outcome)."""
    set_points: SetPoints  # a new value takes effect at the next controller tick
    def state(self) -> State: ...
    @property
    def imu(self) -> Imu:
        """The reading the controller took at its last tick (noise included)."""
    def render(self, width: int = 960, height: int = 540) -> npt.NDArray[np.uint8]:
        """The run so far as an RGB image (height × width × 3): perspective, top and side."""
    @property
    def world(self) -> World: ...
    def trajectory(self) -> dict[str, npt.NDArray[np.float64]]:
        """The recorded samples: the columns of trajectory.csv ('t_s', 'x_m', ...) as arrays."""
    def write_run_folder(self, folder: str) -> None:
        """trajectory.csv, world.resolved.yaml and summary.json into `folder`."""
    # Live read-only views (shape: 3, 4, thrusters or sensors).
    @property
    def position(self) -> npt.NDArray[np.float64]: ...
    @property
    def orientation_xyzw(self) -> npt.NDArray[np.float64]: ...
    @property
    def velocity(self) -> npt.NDArray[np.float64]: ...
    @property
    def angular_velocity(self) -> npt.NDArray[np.float64]: ...
    @property
    def thrust(self) -> npt.NDArray[np.float64]: ...
    @property
    def sensor_speed(self) -> npt.NDArray[np.float64]: ...
    @property
    def sensor_temperature(self) -> npt.NDArray[np.float64]: ...
    @property
    def sensor_voltage(self) -> npt.NDArray[np.float64]: ...
    @property
    def filtered_voltage(self) -> npt.NDArray[np.float64]: ...
    @property
    def sensor_plane_distance(self) -> npt.NDArray[np.float64]: ...

class ThrusterCommands:
    """Commands the simulation reads at each controller tick; write them into `values`."""

    def __init__(self, n: int = 6) -> None: ...
    @property
    def values(self) -> npt.NDArray[np.float64]:
        """One command per thruster in [-1, 1] (a writable view)."""

class FieldSpec:
    """A batch field spec (docs/batch.md): the worlds `snookie batch run` draws."""

    @staticmethod
    def load(path: str) -> FieldSpec:
        """Reads and checks a spec file. Raises InputError."""
    @property
    def file(self) -> str: ...
    @property
    def seed(self) -> int: ...
    @property
    def runs_per_point(self) -> int: ...
    @property
    def grid_points(self) -> int: ...
    def world(self, point: int, run: int) -> World:
        """The world of run `run` at grid point `point`, exactly as the batch runs it."""

class StepPool:
    """Threads that step many simulations at once with the GIL released."""

    def __init__(self, threads: int) -> None: ...
    @property
    def threads(self) -> int: ...
    def step(self, simulations: Sequence[Simulation], n: int) -> list[int]:
        """Up to n physics steps of each simulation; how many each made."""
    def step_tasks(
        self,
        tasks: Sequence[_AvoidanceTask],
        actions: npt.ArrayLike,
        obs: npt.NDArray[np.float64],
        rewards: npt.NDArray[np.float64],
        terminated: npt.NDArray[np.bool_],
        truncated: npt.NDArray[np.bool_],
        ended: npt.NDArray[np.bool_],
    ) -> tuple[list[Optional[dict[str, Any]]], list[int]]:
        """One step of each task whose `ended` flag is not set, into the given rows; `ended`
        becomes terminated or truncated. (infos, the indices skipped), None where skipped."""

class _AvoidanceTask:
    """The per-step work of snookie.env.AvoidanceEnv (python/src/avoidance_task.h)."""

    point: int
    run: int
    def __init__(
        self,
        simulation: Simulation,
        commands: Optional[ThrusterCommands],
        filter_tau: float,
        progress_weight: float,
        clearance_weight: float,
        clearance_range: float,
        collision_reward: float,
        goal_reward: float,
    ) -> None: ...
    def observe(self, obs: npt.NDArray[np.float64]) -> None: ...
    def step(
        self, action: npt.ArrayLike
    ) -> tuple[npt.NDArray[np.float64], float, bool, bool, dict[str, Any]]:
        """(obs, reward, terminated, truncated, info): the environment's step."""
    def info(self, ended: bool) -> dict[str, Any]:
        """The environment's info dict now."""

class Thermistor:
    """Constants of eqs (1)-(4); the defaults are the paper's."""

    A: float
    B: float
    n: float
    C: float
    beta: float
    R0: float
    T0: float
    current: float
    def __init__(self) -> None: ...

class SteadyState:
    speed: float  # [m/s]
    temperature: float  # [K]
    resistance: float  # [Ω]
    voltage: float  # [V]
    sensitivity: float  # dU/dv [V s/m]; NaN at v = 0
    time_constant: float  # [s]

def thermistor_steady_state(
    thermistor: Thermistor, speed: float, water_temperature: float = 293.15
) -> SteadyState:
    """The sensor's steady state in a flow of `speed` [m/s] (paper §III). Raises InputError."""

class RigSensor:
    name: str
    polar: float  # from the direction of motion [rad]
    azimuth: float  # 0 facing the cylinder [rad]
    thermistor: Thermistor
    def __init__(
        self,
        name: str,
        polar: float = ...,
        azimuth: float = 0.0,
        thermistor: Thermistor = ...,
    ) -> None: ...

class DragRig:
    """Fig. 6: a sphere dragged along +x past a vertical cylinder on its +y side."""

    sphere_radius: float
    speed: float
    cylinder_radius: float
    cylinder_offset: float
    half_window: float
    dt: float
    water_temperature: float
    flow_model: str
    sensors: list[RigSensor]  # assign a new list
    def __init__(self) -> None: ...

def run_drag_rig(rig: DragRig) -> dict[str, npt.NDArray[np.float64]]:
    """'time' [s] (0 at the closest approach), 'voltage' and 'speed' (sensors × samples)."""

def cylinder_offset_for_sensor_gap(
    sphere_radius: float, cylinder_radius: float, gap: float
) -> float: ...
