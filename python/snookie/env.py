"""Environments for learning wall avoidance, with the Gymnasium API (gymnasium not required).

``AvoidanceEnv`` draws each episode's world from a batch field spec (docs/batch.md), so an
episode is one run of ``snookie batch run``: ``reset(seed=s)`` draws the grid point and the run
from ``s``, or ``options={"point": p, "run": r}`` names them. One ``step`` is one controller tick
(the world's control rate, 100 Hz by default).

Observation (float64): the eight high-pass filtered sensor voltages [V] (the paper's filter,
τ = ``filter_tau``, at each tick), the IMU channels (depth [m], roll, pitch, yaw [rad], p, q, r
[rad/s]) and the forward speed V1 [m/s]: 16 numbers. The IMU channels are the state at the end
of the step, exact as the paper assumes: a world's IMU noise reaches the autopilot, not the
observation.

Actions, by ``action``:

* ``"setpoints"`` (default): ``[bearing_change, speed]``: the autopilot's bearing set point
  becomes the current yaw plus ``bearing_change`` (within ±π) and its speed ``speed``
  (0 to 0.2 m/s); depth and pitch keep the world's set points.
* ``"thrusters"``: six commands in [-1, 1], held until the next step.

Reward per step: ``progress_weight`` times the progress along the start heading [m];
minus ``clearance_weight`` × (1 − d/``clearance_range``) when the nearest sensor's tangent-plane
distance d is within ``clearance_range``; ``collision_reward`` at a contact and
``goal_reward`` when the world's goal is reached. An episode terminates at a contact, at the
goal or at a divergence, and is truncated at the world's duration (or ``time_limit``).

A step's work (the action, the controller period, the filter, the observation and the reward)
is done in C++ (python/src/avoidance_task.cc), so that it costs little more than the
simulation's own period; ``VectorEnv`` runs it for all its environments on C++ threads.
"""

from __future__ import annotations

import math
from typing import Any, Optional

import numpy as np

from . import _snookie as core

OBS_SIZE = 16


class Box:
    """A box of float64 values, the stand-in for gymnasium.spaces.Box without gymnasium."""

    def __init__(self, low, high, seed: Optional[int] = None):
        self.low = np.asarray(low, dtype=np.float64)
        self.high = np.asarray(high, dtype=np.float64)
        self.shape = self.low.shape
        self.dtype = np.dtype(np.float64)
        self._rng = np.random.default_rng(seed)

    def seed(self, seed: Optional[int] = None) -> None:
        self._rng = np.random.default_rng(seed)

    def sample(self) -> np.ndarray:
        low = np.where(np.isfinite(self.low), self.low, -1.0)
        high = np.where(np.isfinite(self.high), self.high, 1.0)
        return self._rng.uniform(low, high)

    def contains(self, x) -> bool:
        x = np.asarray(x, dtype=np.float64)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    def __repr__(self) -> str:
        return f"Box({self.low}, {self.high})"


def _box(low, high):
    try:
        from gymnasium import spaces  # type: ignore
    except ImportError:
        return Box(low, high)
    return spaces.Box(np.asarray(low, dtype=np.float64), np.asarray(high, dtype=np.float64),
                      dtype=np.float64)


try:  # with gymnasium, a gymnasium.Env (gymnasium.make and its wrappers expect one)
    from gymnasium import Env as _EnvBase  # type: ignore
except ImportError:
    _EnvBase = object


class AvoidanceEnv(_EnvBase):
    """One vehicle in worlds drawn from a field spec; see the module's docstring."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 4}

    def __init__(
        self,
        spec: str,
        action: str = "setpoints",
        time_limit: Optional[float] = None,
        filter_tau: float = 2.0,
        progress_weight: float = 10.0,
        clearance_weight: float = 0.1,
        clearance_range: float = 0.3,
        collision_reward: float = -10.0,
        goal_reward: float = 10.0,
        render_mode: Optional[str] = None,
        render_size: tuple[int, int] = (640, 360),
    ):
        if action not in ("setpoints", "thrusters"):
            raise ValueError(f"action: expected 'setpoints' or 'thrusters', got {action!r}")
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode: expected None or 'rgb_array', got {render_mode!r}")
        self.field_spec = core.FieldSpec.load(spec)
        self.action = action
        self.time_limit = time_limit
        self.filter_tau = filter_tau
        self.progress_weight = progress_weight
        self.clearance_weight = clearance_weight
        self.clearance_range = clearance_range
        self.collision_reward = collision_reward
        self.goal_reward = goal_reward
        self.render_mode = render_mode
        self.render_size = render_size
        inf = np.inf
        self.observation_space = _box(
            [-inf] * 8 + [-inf, -math.pi, -math.pi / 2, -math.pi, -inf, -inf, -inf, -inf],
            [inf] * 8 + [inf, math.pi, math.pi / 2, math.pi, inf, inf, inf, inf],
        )
        if action == "setpoints":
            self.action_space = _box([-math.pi, 0.0], [math.pi, 0.2])
        else:
            self.action_space = _box([-1.0] * 6, [1.0] * 6)
        self._rng = np.random.default_rng()
        self._sim: Optional[core.Simulation] = None
        self._task = None
        self._commands = core.ThrusterCommands(6) if action == "thrusters" else None
        self.point = 0
        self.run = 0

    # The simulation of the current episode (None before the first reset).
    @property
    def simulation(self) -> Optional[core.Simulation]:
        return self._sim

    def reset(self, seed: Optional[int] = None, options: Optional[dict] = None):
        """Draws a world (reproducibly for a given seed) and starts its run: (obs, info)."""
        if seed is not None:
            self._rng = np.random.default_rng(seed)
            self.action_space.seed(seed)
        options = options or {}
        self.point = int(options.get("point", self._rng.integers(self.field_spec.grid_points)))
        self.run = int(options.get("run", self._rng.integers(2**31 - 1)))
        world = self.field_spec.world(self.point, self.run)
        kwargs: dict[str, Any] = {"stop_on_contact": True, "record_interval": 0.1}
        if self.time_limit is not None:
            kwargs["duration"] = self.time_limit
        if self._commands is not None:
            self._commands.values[:] = 0.0
            kwargs["controller"] = self._commands
        else:
            kwargs["avoidance"] = False  # the policy steers; the autopilot flies its set points
        self._sim = core.Simulation(world, **kwargs)
        self._task = core._AvoidanceTask(
            self._sim, self._commands, self.filter_tau, self.progress_weight,
            self.clearance_weight, self.clearance_range, self.collision_reward, self.goal_reward)
        self._task.point, self._task.run = self.point, self.run
        obs = np.zeros(OBS_SIZE)
        self._task.observe(obs)
        return obs, self._task.info(False)

    def step(self, action):
        """One controller period: (obs, reward, terminated, truncated, info).

        info: {"time": t [s], "point": p, "run": r, "outcome": "ok" or, once the episode has
        ended, the run's result ("collision", "reached", "timeout", ...)}."""
        if self._task is None:
            raise RuntimeError("call reset() first")
        return self._task.step(action)

    def render(self):
        """The episode so far as an RGB array (render_mode 'rgb_array'), else None."""
        if self.render_mode != "rgb_array":
            return None
        return self._require().render(*self.render_size)

    def close(self) -> None:
        self._task = None
        self._sim = None

    def _require(self) -> core.Simulation:
        if self._sim is None:
            raise RuntimeError("call reset() first")
        return self._sim


class VectorEnv:
    """n AvoidanceEnvs stepped together in C++ threads with the GIL released.

    ``reset`` and ``step(actions)`` (n rows) return the vector's preallocated arrays (obs
    n × 16, rewards, terminated, truncated; copy them to keep them past the next call) and a
    list of infos. An environment that ended is reset at the next ``step``
    (its seed drawn from the vector's generator), whose row is then the new episode's first
    observation with reward 0 and neither flag set."""

    def __init__(self, n: int, spec: str, threads: int = 2, **kwargs):
        if n < 1:
            raise ValueError("n must be >= 1")
        self.envs = [AvoidanceEnv(spec, **kwargs) for _ in range(n)]
        self.num_envs = n
        self.pool = core.StepPool(threads)
        self.single_observation_space = self.envs[0].observation_space
        self.single_action_space = self.envs[0].action_space
        self.observations = np.zeros((n, OBS_SIZE))
        self.rewards = np.zeros(n)
        self.terminated = np.zeros(n, dtype=bool)
        self.truncated = np.zeros(n, dtype=bool)
        self._ended = np.zeros(n, dtype=bool)  # reset at the next step
        self._rng = np.random.default_rng()

    def reset(self, seed: Optional[int] = None, options: Optional[dict] = None):
        """Resets every environment; env i gets seed + i when a seed is given."""
        if seed is not None:
            self._rng = np.random.default_rng(seed)
        infos = []
        for i, env in enumerate(self.envs):
            obs, info = env.reset(seed=None if seed is None else seed + i, options=options)
            self.observations[i] = obs
            infos.append(info)
        self._ended[:] = False
        return self.observations, infos

    def step(self, actions):
        tasks = [env._task for env in self.envs]  # an env may have been reset by hand
        infos, skipped = self.pool.step_tasks(tasks, actions, self.observations,
                                              self.rewards, self.terminated, self.truncated,
                                              self._ended)
        for i in skipped:
            env = self.envs[i]
            self.observations[i], infos[i] = env.reset(seed=int(self._rng.integers(2**31 - 1)))
            self.rewards[i] = 0.0
            self.terminated[i] = self.truncated[i] = self._ended[i] = False
        return self.observations, self.rewards, self.terminated, self.truncated, infos

    def close(self) -> None:
        for env in self.envs:
            env.close()


def _register() -> None:
    try:
        import gymnasium  # type: ignore
    except ImportError:
        return
    gymnasium.register(id="snookie/Avoidance-v0", entry_point="snookie.env:AvoidanceEnv")


_register()
