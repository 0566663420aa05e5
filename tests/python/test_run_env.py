"""cmpc.run and cmpc.sweep return metrics and records; cmpc.env.LocomotionEnv has the Gymnasium
interface, resets to the same observation for the same seed, and needs no gymnasium."""
import sys

import numpy as np
import pytest

import cmpc
from cmpc.env import OBS_LAYOUT, OBS_SIZE, LocomotionEnv

SHORT = {"name": "short_trot", "duration_s": 2.0, "initial": "standing",
         "commands": [{"t_s": 0.0, "gait": "trot"}, {"t_s": 0.5, "vx_mps": 0.5, "ramp_s": 0.5}],
         "expect": {"no_fall": True, "windows": [{"from_s": 1.5, "to_s": 2.0, "vx_mps": [0.3, 0.7]}]}}


def test_run_returns_the_metrics():
    m = cmpc.run(SHORT)
    assert m["scenario"] == "short_trot" and m["completed"] and m["expect"]["passed"]
    assert m["windows"][0]["vx_mps"] == pytest.approx(0.5, abs=0.2)
    assert m["expect"]["checks"] and all(c["passed"] for c in m["expect"]["checks"])
    again = cmpc.run(SHORT, overrides={"commands[1].vx_mps": 0.0})
    assert abs(again["windows"][0]["vx_mps"]) < 0.2


def test_sweep_returns_records():
    records = cmpc.sweep(SHORT, runs=3, vary="push,friction", jobs=2, push_window_s=(0.5, 1.0))
    assert [r["index"] for r in records] == [0, 1, 2]
    assert all(r["push"] and r["friction"] is not None for r in records)
    assert all(isinstance(r["survived"], bool) for r in records)
    part = cmpc.sweep(SHORT, runs=3, vary="push,friction", jobs=1, push_window_s=(0.5, 1.0), first=1, last=2)
    assert part[0]["seed"] == records[1]["seed"] and part[0]["max_abs_roll_deg"] == records[1]["max_abs_roll_deg"]
    with pytest.raises(ValueError, match="vary 'wind'"):
        cmpc.sweep(SHORT, vary="wind")
    with pytest.raises(ValueError, match="runs"):
        cmpc.sweep(SHORT, runs=0)


def test_operator_sweep_returns_its_tags():
    # one random-operator run (20-40 s simulated; the scenario's robot, estimator and lying start)
    (r,) = cmpc.sweep("scenarios/trot_forward.yaml", runs=1, vary="operator", seed=1)
    assert r["terrain_class"] in ("flat", "low_friction", "slope", "rough", "debris")
    assert "stand" in r["gaits"] and 20.0 <= r["duration_s"] <= 40.0
    assert r["timeline"] and set(e["type"] for e in r["timeline"]) == set(r["events"])
    assert r["survived"] == (r["fall_event"] is None)
    with pytest.raises(ValueError, match="operator_terrain: 'ice'"):
        cmpc.sweep(SHORT, vary="operator", operator_terrain=["ice"])
    with pytest.raises(ValueError, match="noise and payload only"):
        cmpc.sweep(SHORT, vary="operator,push")


def test_env_interface_and_determinism():
    assert "gymnasium" not in sys.modules and "gym" not in sys.modules
    env = LocomotionEnv(ticks_per_step=20, max_duration_s=1.0, render_mode="rgb_array", render_size=(64, 48))
    obs, info = env.reset(seed=4)
    assert obs.shape == (OBS_SIZE,) == env.observation_space.shape and obs.dtype == np.float64
    again, _ = env.reset(seed=4)
    assert np.array_equal(obs, again)
    other, _ = env.reset(seed=5)
    assert not np.array_equal(obs, other)  # sensor noise differs: the estimate-driven plan differs
    env.reset(seed=4)
    action = np.array([0.5, 0.0, 0.0, env.session.nominal_body_height_m])
    assert env.action_space.contains(action)
    steps, truncated, terminated = 0, False, False
    while not (terminated or truncated):
        obs, reward, terminated, truncated, info = env.step(action)
        steps += 1
        assert np.isfinite(reward) and obs.shape == (OBS_SIZE,)
    assert truncated and not terminated and steps == 50
    assert np.array_equal(obs[OBS_LAYOUT["command"]], action)
    assert info["sample"]["gait"] == "trot"
    img = env.render()
    assert img.shape == (48, 64, 3) and img.dtype == np.uint8
    assert "gymnasium" not in sys.modules
    sample = env.action_space.sample()
    assert env.action_space.contains(sample)
    env.close()


def test_env_terminates_on_a_fall():
    env = LocomotionEnv(max_duration_s=5.0)
    env.reset(seed=1)
    env.session.push([0.0, 4000.0, 0.0], 0.4)
    terminated = False
    for _ in range(100):
        _, _, terminated, truncated, info = env.step([0.0, 0.0, 0.0, env.session.nominal_body_height_m])
        if terminated or truncated:
            break
    assert terminated and info["fall"]["fell"]


def test_env_bad_arguments():
    with pytest.raises(ValueError, match="render_mode"):
        LocomotionEnv(render_mode="human")
    with pytest.raises(ValueError, match="gait 'moonwalk'"):
        LocomotionEnv(gait="moonwalk")
    with pytest.raises(ValueError, match="ticks_per_step"):
        LocomotionEnv(ticks_per_step=0)
