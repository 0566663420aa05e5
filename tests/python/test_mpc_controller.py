"""cmpc.Mpc gives the forces of the C++ ConvexMpc (`cmpc qp dump`'s solution) to 1e-9; cmpc.Controller
fed a session's sensor stream computes what the session's controller computed; bad input raises."""
import numpy as np
import pytest

import cmpc

CASES = ["stand", "trot", "bound", "gallop"]


def dump_solution(run_cli, case, path):
    r = run_cli("qp", "dump", "--case", case, "--out", path)
    assert r.returncode == 0, r.stderr
    lines = path.read_text().splitlines()
    i = next(n for n, line in enumerate(lines) if line.strip() == "U")
    return np.array([float(x) for x in lines[i + 1].split()])


@pytest.mark.parametrize("case", CASES)
def test_mpc_forces_match_the_cpp_solve(case, run_cli, tmp_path):
    U = dump_solution(run_cli, case, tmp_path / f"{case}.qp")
    c = cmpc.mpc_case(case)
    mpc = cmpc.Mpc(horizon=c["horizon"], dt_s=c["dt_s"])
    out = mpc.solve(c["x0"], c["reference"], c["contacts"], c["feet"])
    assert out["status"] == "ok" and out["qp_status"] == "optimal"
    assert out["iterations"] >= 0 and out["total_us"] > 0
    # the QP's variables: the stance feet of each step in leg order, 3 forces each
    stance = [out["forces_world_N"][n, leg] for n in range(c["horizon"]) for leg in range(4) if c["contacts"][n, leg]]
    forces = np.concatenate(stance)
    assert forces.shape == U.shape
    np.testing.assert_allclose(forces, U, rtol=0, atol=1e-9)
    assert np.array_equal(out["f_world_N"], out["forces_world_N"][0])
    swing = c["contacts"] == 0
    assert np.all(out["forces_world_N"][swing] == 0)
    assert out["states"].shape == (c["horizon"], 13)


def test_mpc_hand_made_state_and_warm_start():
    mpc = cmpc.Mpc(gait="stand")
    k = mpc.horizon
    x0 = cmpc.make_state([0, 0, 0], [0, 0, 0.45], [0, 0, 0], [0, 0, 0])
    assert x0[12] == -9.8
    feet = np.tile(np.array([[0.3, -0.2, -0.45], [0.3, 0.2, -0.45], [-0.3, -0.2, -0.45], [-0.3, 0.2, -0.45]]), (k, 1, 1))
    out = mpc.solve(x0, np.tile(x0, (k, 1)), np.ones((k, 4)), feet)
    assert out["status"] == "ok"
    assert out["f_world_N"][:, 2].sum() == pytest.approx(mpc.params["mass_kg"] * 9.8, rel=0.02)
    again = mpc.solve(x0, np.tile(x0, (k, 1)), np.ones((k, 4)), feet)  # warm-started
    np.testing.assert_allclose(again["f_world_N"], out["f_world_N"], atol=1e-6)
    mpc.reset_warm_start()


def test_mpc_plans_with_the_robots_body():
    c3 = cmpc.Mpc(gait="trot")
    assert c3.params["mass_kg"] == 43.0 and c3.params["f_max_N"] == 666.0  # Cheetah 3's file: Table I
    mini = cmpc.Mpc(gait="trot", robot="mini_cheetah")
    assert mini.params["mass_kg"] == pytest.approx(8.91, abs=0.01)  # its own multibody model
    assert 100 < mini.params["f_max_N"] < 150  # 70% of what its legs hold at the nominal stance
    assert mini.dt_s == pytest.approx(c3.dt_s * (0.29 / 0.45) ** 0.5)  # Froude-scaled gait timing
    with pytest.raises(ValueError, match="robots/no_such_robot.yaml"):
        cmpc.Mpc(robot="no_such_robot")


def test_mpc_bad_input():
    mpc = cmpc.Mpc(gait="trot")
    k = mpc.horizon
    good = dict(x0=np.zeros(13), reference=np.zeros((k, 13)), contacts=np.ones((k, 4)), feet=np.zeros((k, 4, 3)))
    with pytest.raises(ValueError, match=r"reference \(horizon x 13\): expected a float64 array of shape"):
        mpc.solve(**{**good, "reference": np.zeros((k - 1, 13))})
    with pytest.raises(ValueError, match="x0"):
        mpc.solve(**{**good, "x0": np.zeros(12)})
    with pytest.raises(ValueError, match="feet"):
        mpc.solve(**{**good, "feet": "left"})
    x0 = good["x0"].copy()
    x0[0] = np.nan
    assert mpc.solve(**{**good, "x0": x0})["status"] == "invalid_input"  # reported, not raised
    with pytest.raises(ValueError, match="horizon"):
        cmpc.Mpc(horizon=0)
    with pytest.raises(ValueError, match="mpc.nonsense"):
        cmpc.Mpc(overrides={"mpc.nonsense": 1})
    with pytest.raises(ValueError, match="gait 'moonwalk'"):
        cmpc.Mpc(gait="moonwalk")


def test_controller_alone_matches_the_session(root):
    s = cmpc.Session(root / "scenarios/trot_forward.yaml", overrides=["duration_s=3"])
    ctrl = cmpc.Controller("cheetah3", starts_lying=True)
    compared = 0
    for _ in range(2500):
        s.step(None, 1)
        k = s.sample()
        tau = ctrl.tick(k["sensors"], k["command"])
        t = ctrl.telemetry()
        assert tau.shape == (12,) and tau.dtype == np.float64
        assert np.array_equal(t["f_world_N"], k["f_world_N"])
        assert np.array_equal(t["estimate"]["p_world_m"], k["estimate"]["p_world_m"])
        assert t["gait"] == k["gait"] and t["standing_up"] == k["standing_up"]
        assert t["friction_mu"] == pytest.approx(0.6) and t["friction_slips"] == 0  # no slip at 1 m/s on 0.8
        assert t["safety"]["rejected_ticks"] == 0 and t["safety"]["stale_ticks"] == 0
        compared += 1
    assert k["gait"] == "trot" and compared == 2500


def test_controller_ground_truth_and_bad_input(root):
    ctrl = cmpc.Controller(estimator="ground_truth", starts_lying=False)
    sensors = np.zeros(cmpc.SENSOR_SIZE)
    sensors[cmpc.SENSOR_LAYOUT["imu_quat_body_to_world_wxyz"]] = [1, 0, 0, 0]
    sensors[35] = 1.0
    truth = np.array([0, 0, 0.45, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0], dtype=float)
    assert np.isfinite(ctrl.tick(sensors, cmpc.Command(), ground_truth=truth)).all()
    with pytest.raises(ValueError, match="ground_truth: expected a 13-vector"):
        ctrl.tick(sensors, cmpc.Command())
    with pytest.raises(ValueError, match=r"sensors: expected a float64 array of shape \(36,\)"):
        cmpc.Controller().tick(np.zeros(12), cmpc.Command())
    with pytest.raises(ValueError, match="leg_control.nonsense"):
        cmpc.Controller(overrides={"leg_control.nonsense": 1})
    with pytest.raises(ValueError, match="estimator 'magic'"):
        cmpc.Controller(estimator="magic")
    with pytest.raises(ValueError, match="no_such_robot"):
        cmpc.Controller("no_such_robot")
