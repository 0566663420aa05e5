"""cmpc.Session and cmpc.run against `cmpc run`: the same scenario and seed give the same log.csv;
reset reproduces a fresh session; rendering; bad input raises ValueError with the CLI's message."""
import csv
import math

import numpy as np
import pytest

import cmpc

TROT = "scenarios/trot_forward.yaml"
SETS = ["duration_s=3", "expect.windows[0].from_s=2.5", "expect.windows[0].to_s=3"]


def fixed(x, decimals):
    """A number as log.csv writes it (fixed decimals, no negative zero)."""
    s = f"{x:.{decimals}f}"
    if s.startswith("-") and set(s[1:]) <= set("0."):
        s = s[1:]
    return s


def read_log(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def python_rows(root, seed):
    """log.csv's columns of the true state, estimate, forces, joints and torques, from a Session
    stepped tick by tick with the scenario's commands, as `cmpc run` steps it."""
    s = cmpc.Session(root / TROT, overrides=SETS, stop_after_fall_s=0.5)
    s.reset(seed)
    ticks = round(s.scenario.duration_s / cmpc.TICK_PERIOD_S)
    rows = []
    for _ in range(ticks):
        status = s.step(None, 1)
        k = s.sample()
        row = {"t_s": fixed(k["t_s"], 3), "gait": k["command"].gait}
        for prefix, state in (("", k["truth"]), ("est_", k["estimate"])):
            for name, key in (("x_m y_m z_m", "p_world_m"), ("roll_rad pitch_rad yaw_rad", "rpy_rad"),
                              ("vx_mps vy_mps vz_mps", "v_world_mps"), ("wx_radps wy_radps wz_radps", "omega_world_radps")):
                for n, x in zip(name.split(), state[key]):
                    row[prefix + n] = fixed(x, 6)
        for leg in range(4):
            row[f"true_contact_{leg}"] = fixed(k["foot_contacts"][leg], 0)
            row[f"contact_{leg}"] = fixed(k["contact_scheduled"][leg], 0)
            for a, x in zip("xyz", k["f_world_N"][leg]):
                row[f"f{a}_{leg}"] = fixed(x, 3)
        for j in range(12):
            row[f"q_{j}"] = fixed(k["q_rad"][j], 6)
            row[f"dq_{j}"] = fixed(k["dq_radps"][j], 6)
            row[f"tau_{j}"] = fixed(k["tau_Nm"][j], 3)
        row["standing_up"] = fixed(float(k["standing_up"]), 0)
        row["terrain_z_m"] = fixed(k["terrain_z_m"], 4)
        rows.append(row)
        if status != "ok":
            break
    return rows


def test_session_matches_cmpc_run_log(root, run_cli, tmp_path):
    out = tmp_path / "cli"
    r = run_cli("run", TROT, "--out", out, "--seed", 3, *[a for s in SETS for a in ("--set", s)])
    assert r.returncode in (0, 1), r.stderr
    header, cli_rows = read_log(out / "log.csv")
    py_rows = python_rows(root, 3)
    assert len(py_rows) == len(cli_rows) == 3000
    columns = list(py_rows[0].keys())
    assert len(columns) >= 84
    index = {name: i for i, name in enumerate(header)}
    for n, (py, cli) in enumerate(zip(py_rows, cli_rows)):
        for c in columns:
            assert py[c] == cli[index[c]], f"row {n} column {c}: Python {py[c]} vs cmpc run {cli[index[c]]}"


def test_run_writes_the_same_files_as_cmpc_run(root, run_cli, tmp_path):
    r = run_cli("run", TROT, "--out", tmp_path / "cli", "--seed", 5, *[a for s in SETS for a in ("--set", s)])
    assert r.returncode in (0, 1), r.stderr
    metrics = cmpc.run(root / TROT, overrides=SETS, seed=5, out_dir=tmp_path / "py")
    assert (tmp_path / "py" / "log.csv").read_bytes() == (tmp_path / "cli" / "log.csv").read_bytes()
    assert metrics["seed"] == 5 and metrics["completed"] and not metrics["fell"]
    assert metrics["sim_time_s"] == pytest.approx(3.0)
    assert len(metrics["mpc_solve_us_all"]) > 50


def test_reset_reproduces_a_fresh_session(root):
    a = cmpc.Session(root / TROT, overrides=SETS)
    assert a.step(None, 400) == "ok"
    first = a.sample()
    a.step(None, 300)
    a.reset(a.scenario.seed)
    assert a.time_s == 0.0
    a.step(None, 400)
    again = a.sample()
    b = cmpc.Session(root / TROT, overrides=SETS)
    b.step(None, 400)
    fresh = b.sample()
    for k in ("q_rad", "dq_radps", "tau_Nm", "sensors"):
        assert np.array_equal(first[k], again[k]) and np.array_equal(first[k], fresh[k]), k
    assert np.array_equal(first["truth"]["p_world_m"], fresh["truth"]["p_world_m"])
    c = cmpc.Session(root / TROT, overrides=SETS)
    c.reset(99)  # another seed: other sensor noise
    c.step(None, 400)
    assert not np.array_equal(c.sample()["sensors"], fresh["sensors"])


def test_arrays_are_float64_contiguous_copies(root):
    s = cmpc.Session(root / TROT, overrides=SETS)
    s.step(None, 10)
    k = s.sample()
    for key in ("q_rad", "dq_radps", "tau_Nm", "sensors", "f_world_N", "foothold_world_m", "foot_contacts"):
        a = k[key]
        assert a.dtype == np.float64 and a.flags["C_CONTIGUOUS"], key
    assert k["sensors"].shape == (cmpc.SENSOR_SIZE,)
    assert k["truth"]["R_body_to_world"].shape == (3, 3)
    assert k["f_world_N"].shape == (4, 3)
    before = k["q_rad"].copy()
    s.step(None, 10)
    assert np.array_equal(k["q_rad"], before)  # a copy: stepping does not change it
    del s
    assert np.isfinite(k["q_rad"]).all()


def test_explicit_command_and_push_fall(root):
    s = cmpc.Session({"name": "push", "duration_s": 5.0, "initial": "standing"})
    h = s.nominal_body_height_m
    assert s.step(cmpc.Command(gait="stand", body_height_m=h), 300) == "ok"
    assert s.sample()["command"] == cmpc.Command(gait="stand", body_height_m=h)
    s.step({"gait": "trot", "vx_mps": 0.3, "body_height_m": h}, 200)
    assert s.sample()["gait"] == "trot"
    assert not s.fall()["fell"]
    s.push([0.0, 3000.0, 0.0], 0.3)
    status = "ok"
    for _ in range(40):
        status = s.step(None, 50)
        if s.fall()["fell"]:
            break
    f = s.fall()
    assert f["fell"] and f["reason"] and f["time_s"] > 0.5
    assert status in ("ok", "run_over")


def test_render_shape_and_determinism(root):
    images = []
    for _ in range(2):
        s = cmpc.Session(root / TROT, overrides=SETS)
        s.step(None, 200)
        images.append(s.render(96, 64))
    assert images[0].shape == (64, 96, 3) and images[0].dtype == np.uint8
    assert np.array_equal(images[0], images[1])
    assert images[0].astype(float).var() > 1.0  # not blank
    with pytest.raises(ValueError, match="width and height"):
        s.render(8, 8)


def cli_bad_input_message(run_cli, *args):
    r = run_cli("run", *args, "--out", "/tmp/cmpc-python-test-unused")
    assert r.returncode == 2, r.stderr
    prefix = "cmpc: bad input: "
    assert r.stderr.startswith(prefix), r.stderr
    return r.stderr[len(prefix):].strip()


def test_bad_input_raises_the_cli_message(root, run_cli, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: bad\nduration_s: 3\ncommands:\n  - {t_s: 0, gait: moonwalk}\n")
    for path, overrides in ((bad, None), (root / TROT, ["terrain.friction=-1"]), (root / TROT, ["no_such_key=1"]),
                            (tmp_path / "missing.yaml", None), (root / TROT, ["commands[7].vx_mps=1"])):
        cli = cli_bad_input_message(run_cli, path, *[a for o in overrides or [] for a in ("--set", o)])
        with pytest.raises(ValueError) as e:
            cmpc.Session(path, overrides=overrides)
        assert str(e.value) == cli
        with pytest.raises(ValueError) as e:
            cmpc.run(str(path), overrides=overrides)
        assert str(e.value) == cli
    with pytest.raises(ValueError, match=r"<dict>:2: field `duration_s`"):
        cmpc.Session({"name": "x", "duration_s": "long"})
    with pytest.raises(ValueError, match=r"commands\[0\].gait"):
        cmpc.run({"name": "x", "duration_s": 1.0, "commands": [{"t_s": 0.0, "gait": "moonwalk"}]})
    with pytest.raises(ValueError, match="controller_overrides.mpc.nonsense"):
        cmpc.Session({"name": "x", "duration_s": 1.0, "controller_overrides": {"mpc": {"nonsense": 1}}})
    with pytest.raises(ValueError, match="expected a file path, a dict"):
        cmpc.Session(42)


def test_bad_commands_and_arguments_raise(root):
    s = cmpc.Session(root / TROT, overrides=SETS)
    with pytest.raises(ValueError, match="gait 'moonwalk'"):
        s.step({"gait": "moonwalk"})
    with pytest.raises(ValueError, match="vx_mps: expected a finite number"):
        s.step(cmpc.Command(gait="trot", vx_mps=math.nan))
    with pytest.raises(TypeError):
        s.step({"gait": "trot", "speed": 1.0})
    with pytest.raises(ValueError, match="expected a cmpc.Command"):
        s.step([1.0, 2.0])
    with pytest.raises(ValueError, match="ticks"):
        s.step(None, -1)
    with pytest.raises(ValueError, match=r"force_world_N: expected a float64 array of shape \(3,\), got shape \(2,\)"):
        s.push([1.0, 2.0], 0.1)
    with pytest.raises(ValueError, match="finite"):
        s.push([math.inf, 0.0, 0.0], 0.1)
    assert s.step(None, 5) == "ok"  # still usable
