"""cmpc: convex model-predictive locomotion control (MIT Cheetah 3) simulated in MuJoCo.

The C++ library from Python, with numpy arrays in and out (docs/python.md):

- ``Session``: one simulated run of a scenario (file or dict): ``reset``, ``step``, ``sample``,
  ``fall``, ``push``, ``render``.
- ``Controller``: the controller alone, for another simulator or a robot: ``tick(sensors, command)``.
- ``Mpc``: the convex MPC alone: ``solve(x0, reference, contacts, feet)``.
- ``run`` and ``sweep``: a whole scenario run (its metrics) and the robustness sweep (its records).
- ``cmpc.env.LocomotionEnv``: an environment with the Gymnasium interface (no gymnasium needed).

Bad input raises ``ValueError`` with the command line's message (file, line, field, expected form).
"""
import math
import os

from . import _cmpc
from ._cmpc import (GAITS, SENSOR_SIZE, TICK_PERIOD_S, Command, Scenario, make_state, mpc_case,
                    repo_root, scenario_keys)

__all__ = ["Command", "Controller", "GAITS", "Mpc", "SENSOR_LAYOUT", "SENSOR_SIZE", "Scenario",
           "Session", "TICK_PERIOD_S", "load_scenario", "make_state", "mpc_case", "repo_root", "run",
           "scenario_keys", "scenario_yaml", "sweep"]

#: The sensor vector of Controller.tick and Session.sample()["sensors"]: name -> slice.
SENSOR_LAYOUT = {
    "t_s": slice(0, 1),
    "q_rad": slice(1, 13),
    "dq_radps": slice(13, 25),
    "imu_quat_body_to_world_wxyz": slice(25, 29),
    "gyro_body_radps": slice(29, 32),
    "accel_body_mps2": slice(32, 35),
    "imu_valid": slice(35, 36),
}


# --- YAML text from Python values (dict scenarios and overrides) ---------------------------------

def _plain(v):
    """numpy scalars and arrays as Python values."""
    if hasattr(v, "tolist") and not isinstance(v, (str, bytes)):
        return v.tolist()
    return v


def _key(k):
    if not isinstance(k, str):
        raise ValueError(f"scenario: key {k!r}: expected a string")
    return k


def _flow(v):
    """One value as flow-style YAML."""
    v = _plain(v)
    if v is None:
        return "null"
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return ".nan"
        if math.isinf(v):
            return ".inf" if v > 0 else "-.inf"
        return repr(v)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'
    if isinstance(v, dict):
        return "{" + ", ".join(f"{_flow(_key(k))}: {_flow(x)}" for k, x in v.items()) + "}"
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_flow(x) for x in v) + "]"
    raise ValueError(f"scenario: value {v!r}: expected a number, string, bool, None, list or dict")


def _block(d, indent, lines):
    for k, v in d.items():
        v = _plain(v)
        pad = " " * indent
        if isinstance(v, dict) and v:
            lines.append(f"{pad}{_flow(_key(k))}:")
            _block(v, indent + 2, lines)
        elif isinstance(v, (list, tuple)) and v:
            lines.append(f"{pad}{_flow(_key(k))}:")
            lines.extend(f"{pad}  - {_flow(x)}" for x in v)
        else:
            lines.append(f"{pad}{_flow(_key(k))}: {_flow(v)}")


def scenario_yaml(scenario):
    """The YAML text a dict scenario is read from; its line numbers are those of error messages."""
    if not isinstance(scenario, dict):
        raise ValueError(f"scenario: expected a dict, got {type(scenario).__name__}")
    lines = []
    _block(scenario, 0, lines)
    return "\n".join(lines) + "\n"


def _yaml_value(v):
    """An override's value: a string is YAML text already (as on the command line)."""
    return v if isinstance(v, str) else _flow(v)


def _assignments(overrides):
    """`--set` assignments from a list of "KEY=VALUE" strings or a dict {key: value}."""
    if overrides is None:
        return []
    if isinstance(overrides, dict):
        return [f"{k}={_yaml_value(v)}" for k, v in overrides.items()]
    if isinstance(overrides, str):
        return [overrides]
    return [str(a) for a in overrides]


def _override_map(overrides):
    if overrides is None:
        return {}
    if not isinstance(overrides, dict):
        raise ValueError("overrides: expected a dict of dotted config/controller.yaml keys, e.g. {'mpc.alpha': 1e-5}")
    return {str(k): _yaml_value(v) for k, v in overrides.items()}


def load_scenario(scenario, overrides=None):
    """A Scenario from a file path, a dict with the file's schema, or a Scenario (returned as is).

    ``overrides``: ``--set`` assignments, ["duration_s=3", "commands[1].vx_mps=0.5"] or
    {"duration_s": 3}. A dict scenario is named ``<dict>`` in error messages, with the lines of
    ``scenario_yaml(scenario)``; its relative robot path is relative to the working folder.
    """
    if isinstance(scenario, Scenario):
        if overrides:
            raise ValueError("load_scenario: overrides apply when loading: pass the file path or the dict")
        return scenario
    if isinstance(scenario, (str, os.PathLike)):
        return _cmpc._load_scenario_file(os.fspath(scenario), _assignments(overrides))
    if isinstance(scenario, dict):
        return _cmpc._load_scenario_text(scenario_yaml(scenario), "<dict>", _assignments(overrides))
    raise ValueError(f"scenario: expected a file path, a dict or a cmpc.Scenario, got {type(scenario).__name__}")


class Session(_cmpc._Session):
    """One simulated run: the robot, its terrain and its controller (scenario/session.hpp).

    ``step(command=None, ticks=1)`` runs up to ``ticks`` 1 ms ticks with ``command`` (a Command,
    a dict of its fields, or None for the scenario's own schedule) and returns "ok", "run_over"
    (stop_after_fall_s after a fall) or "diverged". ``sample()`` is what the last tick saw and
    did, as numpy arrays (docs/python.md "Session.sample").
    """

    def __init__(self, scenario, overrides=None, stop_after_fall_s=math.inf):
        super().__init__(load_scenario(scenario, overrides), float(stop_after_fall_s))


class Controller(_cmpc._Controller):
    """The controller alone: ``tick(sensors, command) -> tau_Nm`` once per tick_period_s.

    ``robot``: a name in robots/ or a path ending in .yaml; ``overrides``: dotted keys of
    config/controller.yaml, {"leg_control.swing_natural_frequency_hz": 12}; ``sensors``: the
    SENSOR_SIZE-vector of SENSOR_LAYOUT; torques in joint order (leg * 3 + joint).
    """

    def __init__(self, robot="cheetah3", overrides=None, estimator="kalman", tick_period_s=TICK_PERIOD_S,
                 starts_lying=True, config_dir=None):
        super().__init__(os.fspath(robot), _override_map(overrides), estimator, float(tick_period_s),
                         bool(starts_lying), os.fspath(config_dir) if config_dir else "")


class Mpc(_cmpc._Mpc):
    """The convex MPC alone, with config/controller.yaml's `mpc:` parameters for ``robot``.

    ``horizon`` and ``dt_s`` default to the gait's (horizon_steps, period_s / horizon_steps);
    ``overrides``: dotted controller.yaml keys such as {"mpc.alpha": 1e-5}; ``robot``: a name in
    robots/ or a robot file's path, whose body the MPC plans with (its `controller:` settings, or
    its whole multibody model at the nominal stance).
    """

    def __init__(self, horizon=None, dt_s=None, gait="trot", overrides=None, config_dir=None, robot="cheetah3"):
        super().__init__(horizon, dt_s, gait, _override_map(overrides), os.fspath(config_dir) if config_dir else "",
                         os.fspath(robot))


def run(scenario, overrides=None, seed=None, out_dir=None, log_hz=1000.0):
    """Runs a scenario headless as `cmpc run` does; returns its metrics (summary.json's content,
    plus ``mpc_solve_us_all``, every MPC update's wall time). ``out_dir``: also write log.csv,
    mpc_times.csv and summary.json there, as `cmpc run --out` does."""
    return _cmpc._run(load_scenario(scenario, overrides), seed, os.fspath(out_dir) if out_dir else "", float(log_hz))


def sweep(scenario, overrides=None, runs=10, vary="push", seed=None, jobs=1, push_speed_mps=1.2,
          push_window_s=None, first=None, last=None, operator_terrain=None):
    """The robustness sweep of `cmpc sweep` (runs variants [first, last) of ``runs``, ``jobs``
    threads); returns one dict per run (the columns of runs.csv). ``vary="operator"`` draws random
    operator programs inside the robot's envelope file (docs/reliability.md): each dict then also
    holds ``terrain_class``, ``gaits``, ``events``, ``pushes``, ``duration_s``, ``timeline`` (the
    program's events: ``t_s``, ``type``, ``gait``, ``from_gait``, ``size``) and, for a run that did
    not survive, ``fall_event`` (the last event before the fall) and ``fall_event_before_s``.
    ``operator_terrain``: a list of terrain classes to draw from (as ``--operator-terrain``)."""
    return _cmpc._sweep(load_scenario(scenario, overrides), int(runs), vary, seed, int(jobs), float(push_speed_mps),
                        tuple(push_window_s) if push_window_s is not None else None, first, last,
                        list(operator_terrain) if operator_terrain is not None else None)
