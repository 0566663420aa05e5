#!/usr/bin/python3
"""Two-process runs over DDS (docs/hardware.md): cmpc_sim_robot (the MuJoCo robot) and cmpc_serve
(the controller), with cmpc_operator sending the trot command, on a loopback-only domain of their
own. Each run starts and stops every process itself and checks the simulated robot's log and
summary and the controller's stats.

    dds_runs.py RUN --bin BUILD_DIR --out OUT_DIR      RUN: trot drop_delay state_stop
                                                       controller_killed bad_crc bench

These are wall-clock real-time runs: ctest runs them RUN_SERIAL; with root both processes ask for
SCHED_FIFO, so that other work on the machine (builds) delays them less. The pass criteria are
the in-process scenario's (trot_forward's velocity window, roll and pitch) or physical ones with
slack; `bench` prints the latency and jitter figures of docs/hardware.md instead.
"""
import argparse
import csv
import json
import math
import os
import signal
import subprocess
import sys
import time

ROBOT = "cheetah3"
COMMAND_TIMEOUT_MS = 20.0   # cmpc_sim_robot's defaults: firmware damping 20 ms after the last command,
FIRMWARE_KD = 15.0          # kd 15 N m s/rad
MAX_STATE_AGE_MS = 20.0


class Run:
    def __init__(self, name, bindir, out):
        self.name, self.bindir, self.out = name, bindir, out
        os.makedirs(out, exist_ok=True)
        # a domain of its own (10..229): runs of other checkouts on this machine stay apart
        self.domain = 10 + (os.getpid() * 7919 + time.time_ns() // 1000) % 220
        self.procs = {}
        rt = os.geteuid() == 0 and os.environ.get("CMPC_DDS_REALTIME", "1") != "0"  # CMPC_DDS_REALTIME=0: normal scheduling
        self.rt = ["--realtime-priority", "20"] if rt else []

    def common(self):
        return ["--domain", str(self.domain), "--loopback"]

    def start(self, key, args):
        log = open(os.path.join(self.out, key + ".err"), "w")
        self.procs[key] = subprocess.Popen(args, stdout=log, stderr=subprocess.STDOUT)

    def sim(self, duration_s, extra=()):
        self.start("sim", [os.path.join(self.bindir, "cmpc_sim_robot"), "--robot", ROBOT, "--initial", "standing",
                           "--wait-for-command", "--duration-s", str(duration_s), "--firmware-kd", str(FIRMWARE_KD),
                           "--command-timeout-ms", str(COMMAND_TIMEOUT_MS),
                           "--log", self.path("sim_log.csv"), "--summary", self.path("sim_summary.json")]
                   + self.common() + self.rt + list(extra))

    def serve(self, extra=()):
        self.start("serve", [os.path.join(self.bindir, "cmpc_serve"), "--robot", ROBOT, "--initial", "standing",
                             "--max-state-age-ms", str(MAX_STATE_AGE_MS), "--stats", self.path("serve_stats.json")]
                   + self.common() + self.rt + list(extra))

    def operator(self, duration_s):
        self.start("operator", [os.path.join(self.bindir, "cmpc_operator"), "--gait", "trot", "--vx", "1.0",
                                "--start-after-s", "0.5", "--ramp-s", "1.0", "--duration-s", str(duration_s)]
                   + self.common())

    def path(self, name):
        return os.path.join(self.out, name)

    def wait_sim(self, timeout_s):
        try:
            return self.procs["sim"].wait(timeout=timeout_s)
        except subprocess.TimeoutExpired:
            fail("the simulated robot did not finish within %.0f s" % timeout_s)

    def stop(self, key, sig=signal.SIGTERM, timeout_s=10):
        p = self.procs.get(key)
        if p is None or p.poll() is not None:
            return p.returncode if p else None
        p.send_signal(sig)
        try:
            return p.wait(timeout=timeout_s)
        except subprocess.TimeoutExpired:
            p.kill()
            return p.wait()

    def stop_all(self):
        for key in list(self.procs):
            self.stop(key)

    def log(self):
        with open(self.path("sim_log.csv")) as f:
            rows = list(csv.DictReader(f))
        return [{k: float(v) for k, v in r.items()} for r in rows]

    def summary(self):
        with open(self.path("sim_summary.json")) as f:
            return json.load(f)

    def stats(self):
        with open(self.path("serve_stats.json")) as f:
            return json.load(f)


FAILURES = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        FAILURES.append(what)


def fail(what):
    print("FAIL " + what)
    raise SystemExit(1)


def window(rows, t0, t1):
    w = [r for r in rows if t0 <= r["t_s"] <= t1]
    if not w:
        fail("no log rows in [%.1f, %.1f] s" % (t0, t1))
    return w


def tracking(rows, t0, t1, label):
    """trot_forward's expectations: mean vx in [0.9, 1.1], vy in [-0.1, 0.1] over the window,
    |roll|, |pitch| <= 10 deg over the whole run."""
    w = window(rows, t0, t1)
    vx = sum(r["vx_mps"] for r in w) / len(w)
    vy = sum(r["vy_mps"] for r in w) / len(w)
    roll = max(abs(r["roll_rad"]) for r in rows) * 180 / math.pi
    pitch = max(abs(r["pitch_rad"]) for r in rows) * 180 / math.pi
    check(0.9 <= vx <= 1.1, "%s: mean vx %.3f m/s in [0.9, 1.1] over %.1f..%.1f s" % (label, vx, t0, t1))
    check(-0.1 <= vy <= 0.1, "%s: mean vy %.3f m/s in [-0.1, 0.1]" % (label, vy))
    check(roll <= 10 and pitch <= 10, "%s: max |roll| %.2f deg, |pitch| %.2f deg <= 10" % (label, roll, pitch))


def no_fall(summary):
    check(summary["fall_test_armed"] and not summary["fell"],
          "no fall (%s)" % (summary["fall_reason"] or "upright throughout"))


def never_damped(summary):
    """The robot got the controller's torques throughout: no damping command (the controller's
    safe mode; its stats show stale_sensors at the very end, once the simulated robot has stopped)
    and no command timeout."""
    check(summary["damping_command_ticks"] == 0 and summary["timeout_damping_ticks"] == 0,
          "the robot was never damped (%d damping-command ms, %d timeout ms)"
          % (summary["damping_command_ticks"], summary["timeout_damping_ticks"]))


def run_trot(run, duration_s=12.0, sim_extra=(), label="trot"):
    run.sim(duration_s, sim_extra)
    time.sleep(0.3)
    run.serve()
    run.operator(duration_s + 30)
    run.wait_sim(duration_s * 4 + 30)
    run.stop_all()
    return run.log(), run.summary(), run.stats()


def trot(run):
    rows, summary, stats = run_trot(run)
    no_fall(summary)
    tracking(rows, 8.0, 12.0, "trot 1 m/s through DDS")
    never_damped(summary)
    check(stats["states_rejected_crc"] == 0 and summary["commands_rejected_crc"] == 0, "no CRC mismatch either way")
    check(stats["torque_nonfinite"] == 0, "no non-finite torque")
    print("latency state->command p50 %.0f us, p99 %.0f us; tick lateness p50 %.0f us, p99 %.0f us; slips %d" % (
        stats["latency_us"]["p50"], stats["latency_us"]["p99"], stats["tick_lateness_us"]["p50"],
        stats["tick_lateness_us"]["p99"], summary["slips"]))


def drop_delay(run):
    rows, summary, stats = run_trot(run, 8.0, ["--drop-state", "0.05", "--delay-ms", "2", "--seed", "7"])
    no_fall(summary)
    tracking(rows, 5.0, 8.0, "5% dropped + 2 ms delay")
    total = summary["states_published"] + summary["states_dropped"]
    frac = summary["states_dropped"] / max(total, 1)
    check(0.03 <= frac <= 0.07, "%.1f %% of the state messages dropped (5 %% asked)" % (100 * frac))
    never_damped(summary)


def state_stop(run):
    rows, summary, stats = run_trot(run, 6.0, ["--stop-state-at-s", "4.0"])
    check(stats["safe_mode_reason"] == "stale_sensors", "the controller's guard: %s" % stats["safe_mode_reason"])
    published = [r for r in rows if r["state_published"] == 1]
    last_state_wall = published[-1]["wall_s"]
    after = [r for r in rows if r["wall_s"] > last_state_wall]
    damping = [r for r in after if r["command"] == 2]
    if not damping:
        fail("no damping command reached the robot after the state stream stopped")
    dt_ms = (damping[0]["wall_s"] - last_state_wall) * 1e3
    # the age limit, plus a tick, the way back and the robot's tick (measured 1..3 ms), plus slack
    # for a stall of the controller (its age counts its own ticks); the guard's 50-tick path would be later
    check(MAX_STATE_AGE_MS - 1.0 <= dt_ms <= MAX_STATE_AGE_MS + 20.0,
          "damping command at the robot %.1f ms after the last state (age limit %.0f ms)" % (dt_ms, MAX_STATE_AGE_MS))
    later = [r for r in after if r["wall_s"] >= damping[0]["wall_s"]]
    check(all(r["command"] in (0, 2) for r in later), "only damping from then on (latched)")


def controller_killed(run):
    duration = 8.0
    run.sim(duration)
    time.sleep(0.3)
    run.serve()
    run.operator(duration + 30)
    time.sleep(4.5)  # kill the controller mid-trot, about 4.5 s in (the log has the exact time)
    run.stop("serve", signal.SIGKILL)
    run.wait_sim(duration * 4 + 30)
    run.stop_all()
    rows, summary = run.log(), run.summary()
    commanded = [r for r in rows if r["command"] == 1]
    t_kill = commanded[-1]["t_s"] - 1e-3 * commanded[-1]["command_age_ms"]  # the last command's arrival
    before = [r for r in rows if 1.0 <= r["t_s"] <= t_kill]
    after = [r for r in rows if r["t_s"] > t_kill]
    check(t_kill > 3.5 and len(after) > 1500, "controller killed mid-trot at %.2f s" % t_kill)
    timed_out = [r for r in after if r["command"] == 0]
    t_damp = timed_out[0]["t_s"] if timed_out else float("inf")
    check(t_damp - t_kill <= 1e-3 * COMMAND_TIMEOUT_MS + 0.005, "firmware damping %.0f ms after the last command"
          " (timeout %.0f ms)" % (1e3 * (t_damp - t_kill), COMMAND_TIMEOUT_MS))
    tau_trot = max(r["max_abs_tau_Nm"] for r in before)
    tau_after = max(r["max_abs_tau_Nm"] for r in after)
    # (measured 48..76 N m against 86..88; a 50 ms timeout without the kd ramp gave 163 and 208)
    check(tau_after <= 1.25 * tau_trot, "no torque spike: max |tau| %.1f N m after the kill, %.1f while trotting"
          " (at most 25 %% more)" % (tau_after, tau_trot))
    # sinks slowly: the trunk's fastest fall over any 50 ms after the kill
    z = [(r["t_s"], r["z_m"]) for r in after]
    worst = 0.0
    j = 0
    for i in range(len(z)):
        while j < len(z) and z[j][0] < z[i][0] + 0.05:
            j += 1
        if j < len(z):
            worst = max(worst, (z[i][1] - z[j][1]) / (z[j][0] - z[i][0]))
    check(worst <= 1.5, "the trunk sinks slowly: fastest sink %.2f m/s over 50 ms (at most 1.5; measured 0.53..0.85;"
          " free fall from standing ~3 m/s)" % worst)
    check(after[-1]["z_m"] < rows[0]["z_m"], "it has sunk (%.3f m -> %.3f m)" % (rows[0]["z_m"], after[-1]["z_m"]))


def bad_crc(run):
    rows, summary, stats = run_trot(run, 5.0, ["--corrupt-crc-every", "50", "--corrupt-from-s", "1.0"])
    no_fall(summary)
    corrupted, rejected = summary["states_corrupted"], stats["states_rejected_crc"]
    # KEEP_LAST 1: a corrupted message the next one overwrote before the controller's tick is never seen
    check(corrupted > 50 and 0.7 * corrupted <= rejected <= corrupted,
          "%d of %d corrupted states rejected by the CRC check" % (rejected, corrupted))
    check(stats["guard_rejected_ticks"] == rejected, "every rejection counted by the safety guard (%d)"
          % stats["guard_rejected_ticks"])
    never_damped(summary)  # isolated bad messages are held over, not a persistent fault


def bench(run):
    rows, summary, stats = run_trot(run, 20.0)
    print(json.dumps({"latency_us": stats["latency_us"], "tick_lateness_us": stats["tick_lateness_us"],
                      "tick_compute_us": stats["tick_compute_us"],
                      "late_ticks": stats["late_ticks"], "sim_slips": summary["slips"],
                      "realtime": bool(run.rt)}, indent=2))


RUNS = {f.__name__: f for f in (trot, drop_delay, state_stop, controller_killed, bad_crc, bench)}


def link_stalled(run):
    """Why the controller's guard went to safe mode during the run, when the link went silent for
    longer than the age limit (stale_sensors before the robot stopped): the machine's stall, not
    the behaviour under test. Returns a description, or None when that is not what happened."""
    try:
        stats, rows = run.stats(), run.log()
    except (OSError, ValueError):
        return None
    if stats.get("safe_mode_reason") != "stale_sensors":
        return None
    # the usual end of a run: the robot stopped, the controller's last ticks_stale ticks were stale
    end_t_s = (stats["ticks"] - 1) / stats["rate_hz"]
    if stats["first_stale_t_s"] < 0 or stats["first_stale_t_s"] >= end_t_s - stats["ticks_stale"] / stats["rate_hz"] - 0.01:
        return None
    wall = [r["wall_s"] for r in rows if r["state_published"] == 1]
    gap_ms = 1e3 * max((b - a for a, b in zip(wall, wall[1:])), default=0.0)
    return ("the link was silent for more than %.0f ms at the controller's t = %.3f s (%d stale ticks; the robot's"
            " largest gap between published states %.1f ms, its slips %d; the controller's resyncs %d)"
            % (MAX_STATE_AGE_MS, stats["first_stale_t_s"], stats["ticks_stale"], gap_ms,
               run.summary().get("slips", -1), stats["resyncs"]))


# Wall-clock runs on a shared machine: a stall of a process or of the loopback link longer than the
# age limit sends the controller to safe mode whatever the run tests (that is the guard's job,
# state_stop's test). A run that fails with such a stall is run once more, the stall printed; a
# second failure fails.
ATTEMPTS = 2


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", choices=sorted(RUNS))
    ap.add_argument("--bin", required=True, help="the build folder with cmpc_serve, cmpc_sim_robot, cmpc_operator")
    ap.add_argument("--out", required=True, help="folder for the logs")
    a = ap.parse_args()
    t0 = time.time()
    for attempt in range(1, ATTEMPTS + 1):
        FAILURES.clear()
        out = a.out if attempt == 1 else os.path.join(a.out, "attempt%d" % attempt)
        run = Run(a.run, a.bin, out)
        stalled = None
        try:
            RUNS[a.run](run)
        except SystemExit:
            FAILURES.append("stopped")
        finally:
            run.stop_all()
            for key in run.procs:
                print("--- %s (exit %s): %s" % (key, run.procs[key].returncode, open(run.path(key + ".err")).read().strip()))
        if FAILURES and a.run != "state_stop":
            stalled = link_stalled(run)
        if not FAILURES or stalled is None or attempt == ATTEMPTS:
            break
        print("attempt %d: %s; running again (logs of this attempt in %s)" % (attempt, stalled, out))
    if stalled:
        print("the machine stalled the link: " + stalled)
    print("%s: %.1f s wall" % (a.run, time.time() - t0))
    if FAILURES:
        print("%d check(s) failed" % len(FAILURES))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
