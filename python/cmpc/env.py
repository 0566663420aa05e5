"""An environment with the Gymnasium interface over a cmpc Session; gymnasium itself is not needed.

``LocomotionEnv``: the action is the operator's command, the observation the robot's true state
(layouts in docs/python.md "Environment"):

- action, float64 (4,): [vx_mps, vy_mps (heading frame), yaw_rate_radps, body_height_m], clipped
  to ``action_space``; the gait is fixed per environment (``gait``).
- observation, float64 (OBS_SIZE,): see OBS_LAYOUT.
- reward per step: 1 - |v_xy_heading - command_xy|^2 - 0.1 (yaw_rate - command_yaw_rate)^2
  (true state at the end of the step).
- terminated: the robot fell (the session's fall test) or the physics diverged; truncated: the
  episode reached ``max_duration_s``.
"""
import math

import numpy as np

from . import Command, Session

#: observation index ranges
OBS_LAYOUT = {
    "height_above_terrain_m": slice(0, 1),
    "rpy_rad": slice(1, 4),
    "v_heading_mps": slice(4, 7),
    "omega_world_radps": slice(7, 10),
    "q_rad": slice(10, 22),
    "dq_radps": slice(22, 34),
    "foot_contacts": slice(34, 38),
    "command": slice(38, 42),
}
OBS_SIZE = 42


class Box:
    """The shape of gymnasium.spaces.Box: low, high, shape, dtype, sample(), contains()."""

    def __init__(self, low, high, shape=None, dtype=np.float64, seed=None):
        shape = tuple(shape) if shape is not None else np.shape(low)
        self.low = np.broadcast_to(np.asarray(low, dtype=dtype), shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=dtype), shape).copy()
        self.shape = shape
        self.dtype = np.dtype(dtype)
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)

    def sample(self):
        low = np.where(np.isfinite(self.low), self.low, -1.0)
        high = np.where(np.isfinite(self.high), self.high, 1.0)
        return self._rng.uniform(low, high).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    def __repr__(self):
        return f"Box({self.low}, {self.high}, {self.shape}, {self.dtype})"


def _default_scenario(max_duration_s):
    return {"name": "env", "description": "LocomotionEnv", "duration_s": float(max_duration_s),
            "initial": "standing", "commands": [{"t_s": 0.0, "gait": "stand"}]}


class LocomotionEnv:
    """Gymnasium-shaped: reset(seed=None, options=None) -> (obs, info);
    step(action) -> (obs, reward, terminated, truncated, info); render() -> H x W x 3 uint8.

    ``scenario``: a path or dict (default: flat ground, standing start); ``gait``: the gait of
    every command; ``ticks_per_step``: 1 ms ticks per step (20: 50 Hz); ``settle_s``: ticks run
    at reset with the scenario's own commands (a lying start stands up then).
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 50}

    def __init__(self, scenario=None, overrides=None, gait="trot", ticks_per_step=20, max_duration_s=10.0,
                 settle_s=0.5, render_mode=None, render_size=(320, 240)):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode: expected None or 'rgb_array', got {render_mode!r}")
        if int(ticks_per_step) < 1:
            raise ValueError("ticks_per_step: expected an integer >= 1")
        self.session = Session(scenario if scenario is not None else _default_scenario(max_duration_s + settle_s),
                               overrides)
        self.gait = gait
        Command(gait=gait)  # a bad gait name fails here
        self.ticks_per_step = int(ticks_per_step)
        self.max_duration_s = float(max_duration_s)
        self.settle_ticks = int(round(settle_s / 0.001))
        self.render_mode = render_mode
        self.render_size = tuple(render_size)
        h = self.session.nominal_body_height_m
        self.action_space = Box(low=[-3.0, -1.0, -3.0, 0.6 * h], high=[3.0, 1.0, 3.0, 1.1 * h])
        self.observation_space = Box(low=-np.inf, high=np.inf, shape=(OBS_SIZE,))
        self._command = np.array([0.0, 0.0, 0.0, h])
        self._t0_s = 0.0

    def _observation(self):
        s = self.session.sample()
        truth = s["truth"]
        yaw = truth["rpy_rad"][2]
        c, si = math.cos(yaw), math.sin(yaw)
        v = truth["v_world_mps"]
        v_heading = np.array([c * v[0] + si * v[1], -si * v[0] + c * v[1], v[2]])
        obs = np.concatenate([[s["height_above_terrain_m"]], truth["rpy_rad"], v_heading, truth["omega_world_radps"],
                              s["q_rad"], s["dq_radps"], s["foot_contacts"], self._command])
        return obs, s

    def reset(self, seed=None, options=None):
        """Back to the start (``seed``: the sensor noise; None: the scenario's seed)."""
        self.session.reset(seed)
        self._command = np.array([0.0, 0.0, 0.0, self.session.nominal_body_height_m])
        if self.settle_ticks:
            self.session.step(None, self.settle_ticks)
        self._t0_s = self.session.time_s
        obs, s = self._observation()
        return obs, {"t_s": s["t_s"], "sample": s}

    def step(self, action):
        a = np.clip(np.asarray(action, dtype=np.float64).reshape(4), self.action_space.low, self.action_space.high)
        self._command = a
        command = Command(gait=self.gait, vx_mps=a[0], vy_mps=a[1], yaw_rate_radps=a[2], body_height_m=a[3])
        status = self.session.step(command, self.ticks_per_step)
        obs, s = self._observation()
        v = obs[OBS_LAYOUT["v_heading_mps"]]
        wz = obs[OBS_LAYOUT["omega_world_radps"]][2]
        reward = 1.0 - ((v[0] - a[0]) ** 2 + (v[1] - a[1]) ** 2) - 0.1 * (wz - a[2]) ** 2
        fall = self.session.fall()
        terminated = bool(fall["fell"]) or status == "diverged"
        truncated = not terminated and (self.session.time_s - self._t0_s >= self.max_duration_s - 1e-9
                                        or status == "run_over")
        info = {"t_s": s["t_s"], "status": status, "fall": fall, "sample": s}
        return obs, float(reward), terminated, truncated, info

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        return self.session.render(*self.render_size)

    def close(self):
        pass
