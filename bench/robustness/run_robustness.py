#!/usr/bin/env python3
"""Robustness benchmark of registration and mapping over many missions (stdlib only).

The figure every registration or mapping change reports: for each scene (jetty 180 s,
platform 60 s, boat 60 s) x sea state (calm, moderate, rough) x mode (online, offline),
the median and the worst case over N seeds picked by a stated rule (seed = 1000 + k,
k = 0..N-1; seeds 1-12 were used for tuning and are excluded by it), sonar off, default
parameters. Per mission: exit code of reconstruct, ATE, scans used / rejected, tracked
share and track-lost intervals, above-water mesh accuracy and completeness of the
observed surface (offline), characteristic-ratio error, wall time and peak RSS. The
summaries are checked against TARGETS below. bench/robustness/README.md has the details.

Full run (2-3 hours on the idle 2-core machine, ~10 h at a load of 10; resumable: rerun it):
  /usr/bin/python3 bench/robustness/run_robustness.py --cli build/release/bin/waterline-cli
Quick check (a few minutes; scaled durations are never compared with the targets):
  /usr/bin/python3 bench/robustness/run_robustness.py --scenes platform,boat --seeds 2 \\
      --seas rough --duration-scale 0.25 --work /tmp/wl-robust-smoke
"""
import argparse
import concurrent.futures
import datetime
import fcntl
import hashlib
import json
import os
import platform as platform_mod
import re
import shutil
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
FORMAT_VERSION = 1

# Missions: scene -> duration in seconds (real-duration runs only are compared with targets).
SCENES = {"jetty": 180.0, "platform": 60.0, "boat": 60.0}
SEAS = ["calm", "moderate", "rough"]
MODES = ["online", "offline"]
# The seed rule. Seeds 1-12 were used while tuning the registration, so they are excluded.
SEED_BASE = 1000
DEFAULT_SEED_COUNT = 20
TRACKED_MIN_PCT = 95.0  # a mission below this tracked share counts as a robustness failure


def seed_rule_text(n, base=SEED_BASE):
    return (f"seed = {base} + k, k = 0..{n - 1} (N = {n}; default N = {DEFAULT_SEED_COUNT}); "
            f"seeds 1-12 were used for tuning and are excluded by this rule")


def seeds_of_rule(n, base=SEED_BASE):
    return [base + k for k in range(n)]


# Targets, checked per scene x sea x mode group. "limit" per scene (a scene not listed is
# not checked). stat: median or worst (max for errors and times, min for tracked share and
# completeness). A mission without the figure (failed run, no mesh, ...) counts as the worst
# possible value, so a crash can never pass a target.
TARGETS = [
    {"id": "tracked_every_mission", "what": "every mission >= 95 % tracked",
     "figure": "tracked_pct", "stat": "worst", "op": ">=", "modes": ["online", "offline"],
     "limit": {"jetty": 95.0, "platform": 95.0, "boat": 95.0}},
    {"id": "ate_worst", "what": "worst ATE (% of path)",
     "figure": "ate_rmse_pct", "stat": "worst", "op": "<=", "modes": ["online", "offline"],
     "limit": {"jetty": 0.25, "platform": 0.75, "boat": 0.75}},
    {"id": "ate_median", "what": "median ATE (% of path)",
     "figure": "ate_rmse_pct", "stat": "median", "op": "<=", "modes": ["online", "offline"],
     "limit": {"jetty": 0.08, "platform": 0.4, "boat": 0.4}},
    {"id": "mesh_p95_median", "what": "median above-water mesh accuracy p95 (m)",
     "figure": "above_mesh_accuracy_p95_m", "stat": "median", "op": "<=", "modes": ["offline"],
     "limit": {"jetty": 0.12}},
    {"id": "mesh_p95_worst", "what": "worst above-water mesh accuracy p95 (m)",
     "figure": "above_mesh_accuracy_p95_m", "stat": "worst", "op": "<=", "modes": ["offline"],
     "limit": {"jetty": 0.16}},
    {"id": "completeness_median", "what": "median above-water completeness of the observed surface (%)",
     "figure": "above_mesh_completeness_observed_pct", "stat": "median", "op": ">=", "modes": ["offline"],
     "limit": {"jetty": 90.0, "platform": 90.0, "boat": 90.0}},
    {"id": "completeness_worst", "what": "worst above-water completeness of the observed surface (%)",
     "figure": "above_mesh_completeness_observed_pct", "stat": "worst", "op": ">=", "modes": ["offline"],
     "limit": {"jetty": 85.0, "platform": 85.0, "boat": 85.0}},
    {"id": "ratio_median", "what": "median characteristic-ratio error (%)",
     "figure": "ratio_error_pct", "stat": "median", "op": "<=", "modes": ["offline"],
     "limit": {"jetty": 1.5, "platform": 1.5, "boat": 1.5}},
    {"id": "ratio_worst", "what": "worst characteristic-ratio error (%)",
     "figure": "ratio_error_pct", "stat": "worst", "op": "<=", "modes": ["offline"],
     "limit": {"jetty": 3.0, "platform": 3.0, "boat": 3.0}},
    # The same ratio against the truth the sensors observed (metrics.json
    # ratio_error_observed_pct, docs/metrics.md): the model's shape error without the part
    # of ratio_error_pct that comes from the surface no sensor saw (the jetty's deck top).
    {"id": "ratio_observed_median", "what": "median characteristic-ratio error against the observed truth (%)",
     "figure": "ratio_error_observed_pct", "stat": "median", "op": "<=", "modes": ["offline"],
     "limit": {"jetty": 1.5, "platform": 1.5, "boat": 1.5}},
    {"id": "ratio_observed_worst", "what": "worst characteristic-ratio error against the observed truth (%)",
     "figure": "ratio_error_observed_pct", "stat": "worst", "op": "<=", "modes": ["offline"],
     "limit": {"jetty": 3.0, "platform": 3.0, "boat": 3.0}},
    {"id": "offline_wall_worst", "what": "worst offline whole-run wall time (s, measured around the process)",
     "figure": "process_wall_s", "stat": "worst", "op": "<", "modes": ["offline"],
     "limit": {"jetty": 60.0, "platform": 60.0, "boat": 60.0}},
]

# Figures summarised per group: name -> the direction that is worse ("max": larger is worse).
FIGURES = {
    "ate_rmse_pct": "max", "ate_rmse_m": "max", "ate_max_m": "max", "rpe_trans_pct": "max",
    "tracked_pct": "min", "lost_s": "max", "lost_intervals": "max", "recoveries": "max",
    "scans_used": "min", "scans_rejected": "max",
    "above_mesh_accuracy_p95_m": "max", "above_mesh_accuracy_mean_m": "max",
    "above_mesh_completeness_observed_pct": "min", "ratio_error_pct": "max",
    "ratio_error_observed_pct": "max",
    "process_wall_s": "max", "report_wall_s": "max", "peak_rss_mb": "max",
    "evaluate_wall_s": "max", "simulate_wall_s": "max",
}


def now_iso():
    return datetime.datetime.now(datetime.timezone.utc).astimezone().isoformat(timespec="seconds")


def hms(seconds):
    if seconds is None:
        return "?"
    seconds = int(round(seconds))
    return f"{seconds // 3600}:{seconds // 60 % 60:02d}:{seconds % 60:02d}"


def fmt(v, nd=3):
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.{nd}f}"
    return str(v)


def loud(msg):
    bar = "!" * 78
    sys.stdout.write(f"{bar}\n!! {msg}\n{bar}\n")
    sys.stdout.flush()


# --------------------------------------------------------------------------------------
# Processes: own session (so Ctrl-C reaches the script only and is forwarded once), polled
# so a stop request or a time-out is noticed; resource usage from wait4.

class Processes:
    def __init__(self):
        self.stop = threading.Event()
        self._lock = threading.Lock()
        self._running = {}  # pid -> Popen
        self._signals = 0

    def on_signal(self, signum, _frame):
        self._signals += 1
        self.stop.set()
        with self._lock:
            pids = list(self._running)
        if self._signals == 1:
            sys.stdout.write(f"\n*** {signal.Signals(signum).name}: stopping (the missions running now are "
                             f"not recorded; records so far are kept; rerun the same command to resume). "
                             f"Again to kill.\n")
            sig = signal.SIGINT
        else:
            sig = signal.SIGKILL
        sys.stdout.flush()
        for pid in pids:
            try:
                os.killpg(pid, sig)
            except ProcessLookupError:
                pass

    def run(self, cmd, log_path, timeout_s=None):
        """Runs cmd with stdout+stderr to log_path. Returns dict(exit_code, wall_s, timed_out,
        cancelled, user_s, sys_s, maxrss_mb)."""
        with open(log_path, "w") as log:
            log.write("$ " + " ".join(cmd) + "\n")
            log.flush()
            t0 = time.monotonic()
            p = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                 start_new_session=True)
            with self._lock:
                self._running[p.pid] = p
            timed_out = False
            try:
                while True:
                    pid, status, ru = os.wait4(p.pid, os.WNOHANG)
                    if pid == p.pid:
                        break
                    if timeout_s and not timed_out and time.monotonic() - t0 > timeout_s:
                        timed_out = True
                        os.killpg(p.pid, signal.SIGTERM)
                    time.sleep(0.05)
            finally:
                with self._lock:
                    self._running.pop(p.pid, None)
            wall = time.monotonic() - t0
            p.returncode = os.waitstatus_to_exitcode(status)
        return {"exit_code": p.returncode, "wall_s": round(wall, 3), "timed_out": timed_out,
                "cancelled": self.stop.is_set(), "user_s": round(ru.ru_utime, 2),
                "sys_s": round(ru.ru_stime, 2), "maxrss_mb": round(ru.ru_maxrss / 1024.0, 1)}


def capture(cmd):
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=60)
        return p.returncode, p.stdout
    except (OSError, subprocess.TimeoutExpired) as e:
        return None, str(e)


# --------------------------------------------------------------------------------------
# The binary: version, git commit, --sea support.

def binary_identity(cli):
    rc, out = capture([cli, "--version"])
    if rc != 0:
        raise SystemExit(f"error: {cli} --version failed ({rc}): {out.strip()[:300]}\n"
                         f"build it first (docs/cli.md) or pass --cli PATH")
    version = out.strip().splitlines()[-1] if out.strip() else "?"
    cli_dir = os.path.dirname(os.path.realpath(cli))
    rc, commit = capture(["git", "-C", cli_dir, "rev-parse", "HEAD"])
    commit = commit.strip() if rc == 0 else None
    rc, st = capture(["git", "-C", cli_dir, "status", "--porcelain", "--untracked-files=no"])
    dirty = bool(st.strip()) if rc == 0 else None
    rc, ctime = capture(["git", "-C", cli_dir, "log", "-1", "--format=%ct"])
    h = hashlib.sha256()
    with open(os.path.realpath(cli), "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    ident = {"version": version, "commit": commit, "dirty": dirty, "cli": os.path.realpath(cli),
             "sha256": h.hexdigest(), "binary_mtime": datetime.datetime.fromtimestamp(
                 os.path.getmtime(cli)).astimezone().isoformat(timespec="seconds")}
    ident["key"] = binary_key(ident)
    ident["stale_warning"] = None
    if rc == 0 and ctime.strip().isdigit() and os.path.getmtime(cli) < int(ctime.strip()):
        ident["stale_warning"] = "the binary is older than the commit it reports: rebuild it?"
    return ident


def binary_key(b):
    """What a record must match to be skipped on a rerun: the version and git commit, and the
    binary's own hash (a rebuild from modified sources reports the same version and commit).
    The tree's dirty flag is recorded but not part of it: editing a doc must not void hours of
    records when the binary is the same."""
    return f"{b.get('version')}|{b.get('commit')}|{(b.get('sha256') or '')[:16]}"


def make_key(scene, sea, seed, dur, mode, binary, sea_flag):
    return f"{scene}|{sea}|{seed}|{float(dur):g}|{mode}|{binary_key(binary)}|sea_flag={bool(sea_flag)}"


def sea_support(cli):
    rc, out = capture([cli, "simulate", "--help"])
    supported = rc == 0 and re.search(r"--sea\b", out or "") is not None
    names = [s for s in SEAS if supported and re.search(rf"\b{s}\b", out)]
    return {"supported": supported, "names_in_help": names}


# --------------------------------------------------------------------------------------
# Reading the outputs.

def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def derive_track(report):
    """Fallback tracked share from scans_detail[] (t, used/status): a gap between
    consecutive used scans (the first and last scan tried bound the span) longer than
    2 * dt_s counts as lost time, the whole gap."""
    detail = report.get("scans_detail") or []
    params = report.get("parameters") or {}
    dt = params.get("dt_s", 1.0)
    if isinstance(dt, dict):
        dt = dt.get("value", 1.0)
    rows = sorted(((s.get("t"), s) for s in detail if isinstance(s.get("t"), (int, float))), key=lambda r: r[0])
    if len(rows) < 2:
        return None
    t_first, t_last = rows[0][0], rows[-1][0]
    span = t_last - t_first
    if span <= 0:
        return None

    def is_used(s):
        if "used" in s:
            return bool(s["used"])
        return s.get("status") == "used"

    used_t = [t for t, s in rows if is_used(s)]
    bounds = [t_first] + used_t + [t_last]
    lost, intervals = 0.0, []
    for a, b in zip(bounds, bounds[1:]):
        if b - a > 2 * dt:
            reasons = {}
            for t, s in rows:
                if a < t < b and not is_used(s):
                    reasons[s.get("status", "?")] = reasons.get(s.get("status", "?"), 0) + 1
            reason = max(reasons, key=reasons.get) if reasons else "no_scan_tried"
            intervals.append({"start_s": round(a, 3), "end_s": round(b, 3), "reason": reason,
                              "rejected_by_reason": reasons})
            lost += b - a
    return {"source": "derived", "tracked_pct": round(100.0 * (1.0 - lost / span), 3),
            "lost_intervals": intervals, "recoveries": None, "lost_s": round(lost, 3),
            "span_s": round(span, 3), "dt_s": dt,
            "rule": "gap between consecutive used scans (scans_detail) > 2*dt_s counts as lost, whole gap"}


def track_figures(report):
    tr = report.get("track")
    if isinstance(tr, dict) and tr.get("tracked_pct") is not None:
        intervals = tr.get("lost_intervals") or []
        lost = 0.0
        for iv in intervals:
            try:
                lost += float(iv["end_s"]) - float(iv["start_s"])
            except (KeyError, TypeError, ValueError):
                pass
        out = {"source": "report", "tracked_pct": tr.get("tracked_pct"), "lost_intervals": intervals,
               "recoveries": tr.get("recoveries"), "lost_s": round(lost, 3)}
        out["report_track"] = {k: v for k, v in tr.items() if k not in ("lost_intervals",)}
        return out
    return derive_track(report)


def metric_fields(m):
    above = m.get("above") or {}
    det = m.get("details") or {}
    first = det.get("ate_first_pose") or {}
    return {
        "ate_rmse_pct": m.get("ate_rmse_pct"), "ate_rmse_m": m.get("ate_rmse_m"),
        "ate_max_m": first.get("max_m"), "rpe_trans_pct": m.get("rpe_trans_pct"),
        "mesh_source": m.get("mesh_source"),
        "above_mesh_accuracy_p95_m": above.get("mesh_accuracy_p95_m"),
        "above_mesh_accuracy_mean_m": above.get("mesh_accuracy_mean_m"),
        "above_mesh_completeness_pct": above.get("mesh_completeness_pct"),
        "above_observed_pct": above.get("observed_pct"),
        "above_mesh_completeness_observed_pct": above.get("mesh_completeness_observed_pct"),
        "ratio_error_pct": m.get("ratio_error_pct"),
        "ratio_error_observed_pct": m.get("ratio_error_observed_pct"),
        "truth_path_length_m": det.get("truth_path_length_m"),
        "unmatched_poses": det.get("unmatched_poses"),
    }


def derive(rec):
    """The flat figures summarised per group, and flags for runs that look fine by their exit
    code and are not. Computed from the raw parts of a record, again whenever records are
    loaded, so --summarise-only applies the current definitions to old records."""
    if rec.get("status") != "ran":
        return rec
    rr, sim = rec["reconstruct"], rec.get("simulate") or {}
    fig = {"process_wall_s": rr["wall_s"], "simulate_wall_s": sim.get("wall_s"),
           "evaluate_wall_s": (rec.get("evaluate") or {}).get("wall_s")}
    flags = []
    rep, scans, tr, mf = rec.get("report"), rec.get("scans") or {}, rec.get("track"), rec.get("metrics")
    if rep is None:
        flags.append("no_report")
    else:
        fig.update({"report_wall_s": rep.get("wall_s"), "peak_rss_mb": rep.get("peak_rss_mb"),
                    "scans_used": scans.get("used"), "scans_rejected": scans.get("rejected")})
    if tr:
        fig.update({"tracked_pct": tr.get("tracked_pct"), "lost_s": tr.get("lost_s"),
                    "lost_intervals": len(tr.get("lost_intervals") or []), "recoveries": tr.get("recoveries")})
    if "evaluate" not in rec:
        flags.append("no_trajectory")
    elif mf is None:
        flags.append("evaluate_failed")
    else:
        fig.update({"ate_rmse_pct": mf["ate_rmse_pct"], "ate_rmse_m": mf["ate_rmse_m"],
                    "ate_max_m": mf["ate_max_m"], "rpe_trans_pct": mf["rpe_trans_pct"]})
        # Surface figures and the ratio error of a mesh only: online, evaluate measures map.ply,
        # whose stray water returns make its extents, hence the ratio error, meaningless
        # (platform 15 s: L x W 42 x 41 m against 12 x 7 m, ratio error 151 %).
        if mf["mesh_source"] == "mesh.ply":
            for x in ("above_mesh_accuracy_p95_m", "above_mesh_accuracy_mean_m",
                      "above_mesh_completeness_observed_pct", "ratio_error_pct",
                      "ratio_error_observed_pct"):
                fig[x] = mf[x]
        elif rec["mode"] == "offline":
            flags.append("no_mesh")
    worst = next(t for t in TARGETS if t["id"] == "ate_worst")["limit"].get(rec["scene"])
    if rr["exit_code"] == 0 and rec.get("duration_scale", 1.0) == 1.0:  # targets hold for real durations
        if worst is not None and (fig.get("ate_rmse_pct") or 0) > worst:
            flags.append("exit0_ate_above_worst_target")
        if fig.get("tracked_pct") is not None and fig["tracked_pct"] < TRACKED_MIN_PCT:
            flags.append("exit0_tracked_below_95")
    if rr.get("timed_out"):
        flags.append("timed_out")
    rec["figures"], rec["flags"] = fig, flags
    return rec


# --------------------------------------------------------------------------------------
# One mission (simulate once, then every mode still missing, each followed by evaluate).

class Bench:
    def __init__(self, args, ident, sea, procs, records_path):
        self.a, self.ident, self.sea, self.procs = args, ident, sea, procs
        self.records_path = records_path
        self.write_lock = threading.Lock()
        self.done_keys = set()
        self.progress = {"done": 0, "total": 0, "t0": time.monotonic(), "costs": {}, "per_s": []}

    def mission_id(self, scene, sea, seed, dur):
        return f"{scene}_{sea}_{dur:g}s_seed{seed}"

    def record_key(self, scene, sea, seed, dur, mode):
        return make_key(scene, sea, seed, dur, mode, self.ident, self.sea["supported"])

    def append(self, rec):
        line = json.dumps(rec, sort_keys=True)
        with self.write_lock:
            with open(self.records_path, "a") as f:
                f.write(line + "\n")
                f.flush()
                os.fsync(f.fileno())
            self.done_keys.add(rec["key"])

    def simulate(self, scene, sea, seed, dur, mission, logdir):
        stamp_path = os.path.join(mission, ".robustness-stamp.json")
        stamp = {"scene": scene, "sea": sea, "seed": seed, "duration_s": dur, "binary": self.ident["key"],
                 "sea_flag": self.sea["supported"]}
        if os.path.exists(os.path.join(mission, "mission.json")) and read_json(stamp_path) == stamp:
            return {"exit_code": 0, "wall_s": None, "reused": True}
        shutil.rmtree(mission, ignore_errors=True)
        cmd = [self.a.cli, "simulate", "--scene", scene, "--duration", f"{dur:g}", "--seed", str(seed),
               "--sonar", "off", "--out", mission]
        if self.sea["supported"]:
            cmd += ["--sea", sea]
        r = self.procs.run(cmd, os.path.join(logdir, "simulate.log"), self.a.timeout)
        r["reused"] = False
        r["cmd"] = cmd
        if r["exit_code"] == 0 and not r["cancelled"]:
            with open(stamp_path, "w") as f:
                json.dump(stamp, f)
        return r

    def run_mode(self, scene, sea, k, seed, dur, mode, mission, sim, mid):
        a = self.a
        run_name = f"{mid}_{mode}"
        rundir = os.path.join(a.work, "runs", run_name)
        os.makedirs(rundir, exist_ok=True)
        out = os.path.join(a.work, "results", run_name)
        shutil.rmtree(out, ignore_errors=True)  # a fresh folder: no stage cache, whole-run wall time
        load_start = os.getloadavg()
        cmd = [a.cli, "reconstruct", mission, "--out", out, "--mode", mode]
        rr = self.procs.run(cmd, os.path.join(rundir, "reconstruct.log"), a.timeout)
        if rr["cancelled"]:
            shutil.rmtree(out, ignore_errors=True)
            return None
        rec = {"format": FORMAT_VERSION, "key": self.record_key(scene, sea, seed, dur, mode), "status": "ran",
               "scene": scene, "sea": sea, "sea_flag": self.sea["supported"], "k": k, "seed": seed,
               "duration_s": dur, "duration_scale": a.duration_scale, "mode": mode,
               "binary": {x: self.ident[x] for x in ("version", "commit", "dirty", "sha256", "key")},
               "finished": now_iso(), "load_avg_start": [round(x, 2) for x in load_start], "jobs": a.jobs,
               "simulate": {x: sim.get(x) for x in ("exit_code", "wall_s", "reused", "user_s", "sys_s",
                                                   "maxrss_mb")},
               "reconstruct": {x: rr[x] for x in ("exit_code", "wall_s", "timed_out", "user_s", "sys_s",
                                                  "maxrss_mb")},
               "cmd": " ".join(cmd)}
        rep = read_json(os.path.join(out, "report.json"))
        if rep is not None:
            shutil.copyfile(os.path.join(out, "report.json"), os.path.join(rundir, "report.json"))
            scans = rep.get("scans") or {}
            rec["scans"] = {x: scans.get(x) for x in ("available", "read", "used", "rejected",
                                                     "rejected_by_reason", "tracked") if x in scans}
            rec["report"] = {"wall_s": rep.get("wall_s"), "peak_rss_mb": rep.get("peak_rss_mb"),
                             "waterline_version": rep.get("waterline_version"),
                             "stage_wall_s": {n: s.get("wall_s") for n, s in (rep.get("stages") or {}).items()},
                             "icp": rep.get("icp"), "outputs": rep.get("outputs")}
            rec["track"] = track_figures(rep)
        if os.path.exists(os.path.join(out, "trajectory.tum")):
            er = self.procs.run([a.cli, "evaluate", out, "--truth", mission],
                                os.path.join(rundir, "evaluate.log"), a.timeout)
            if er["cancelled"]:
                shutil.rmtree(out, ignore_errors=True)
                return None
            rec["evaluate"] = {x: er[x] for x in ("exit_code", "wall_s", "timed_out", "user_s", "sys_s")}
            m = read_json(os.path.join(out, "metrics.json")) if er["exit_code"] == 0 else None
            if m is not None:
                shutil.copyfile(os.path.join(out, "metrics.json"), os.path.join(rundir, "metrics.json"))
                rec["metrics"] = metric_fields(m)
        derive(rec)
        if not a.keep:
            shutil.rmtree(out, ignore_errors=True)
        return rec

    def run_unit(self, unit):
        scene, sea, k, seed, dur, modes = unit
        a = self.a
        if self.procs.stop.is_set():
            return
        mid = self.mission_id(scene, sea, seed, dur)
        mission = os.path.join(a.work, "missions", mid)
        logdir = os.path.join(a.work, "runs", mid)
        os.makedirs(logdir, exist_ok=True)
        sim = self.simulate(scene, sea, seed, dur, mission, logdir)
        if sim.get("cancelled"):
            return
        if sim["exit_code"] != 0:
            loud(f"simulate failed (exit {sim['exit_code']}) for {mid}: see {logdir}/simulate.log")
            for mode in modes:
                rec = {"format": FORMAT_VERSION, "key": self.record_key(scene, sea, seed, dur, mode),
                             "status": "simulate_failed", "scene": scene, "sea": sea, "k": k, "seed": seed,
                             "duration_s": dur, "duration_scale": a.duration_scale, "mode": mode,
                             "simulate": {x: sim.get(x) for x in ("exit_code", "wall_s", "timed_out")},
                             "sea_flag": self.sea["supported"], "finished": now_iso(),
                             "binary": {x: self.ident[x] for x in ("version", "commit", "dirty", "sha256", "key")}}
                self.append(rec)
                self.tick(scene, mode, rec, dur, None)
            return
        for i, mode in enumerate(modes):
            t_mode = time.monotonic()
            rec = self.run_mode(scene, sea, k, seed, dur, mode, mission, sim, mid)
            if rec is None:
                return
            self.append(rec)
            share = (time.monotonic() - t_mode) + ((sim.get("wall_s") or 0) / len(modes))
            self.tick(scene, mode, rec, dur, share)
        if not a.keep:
            shutil.rmtree(mission, ignore_errors=True)

    def tick(self, scene, mode, rec, dur, cost):
        with self.write_lock:
            p = self.progress
            p["done"] += 1
            if cost is not None:
                p["costs"].setdefault((scene, mode), []).append(cost)
                p["per_s"].append(cost / dur)
            elapsed = time.monotonic() - p["t0"]
            if (scene, mode, dur) in p["todo_left"]:
                p["todo_left"].remove((scene, mode, dur))
            remaining = 0.0
            for (sc, md, d) in p["todo_left"]:
                c = p["costs"].get((sc, md))
                if c:
                    remaining += statistics.mean(c)
                elif p["per_s"]:
                    remaining += statistics.mean(p["per_s"]) * d
                else:
                    remaining = None
                    break
            eta = None if remaining is None else remaining / max(1, self.a.jobs)
            n, tot = p["done"], p["total"]
            line = f"[{n:3d}/{tot} {100 * n / max(1, tot):3.0f}%] {scene:8s} " + (
                f"{rec['sea']:8s} seed {rec['seed']} {mode:7s} " if rec else f"{mode:7s} ")
            if rec and rec.get("status") == "ran":
                f = rec["figures"]
                tr = rec.get("track") or {}
                line += (f"exit {rec['reconstruct']['exit_code']}  ATE {fmt(f.get('ate_rmse_pct'))} % "
                         f"({fmt(f.get('ate_rmse_m'))} m)  tracked {fmt(f.get('tracked_pct'), 1)} % "
                         f"({tr.get('source', '-')})  used {fmt(f.get('scans_used'))} rej "
                         f"{fmt(f.get('scans_rejected'))}")
                if mode == "offline":
                    line += (f"  p95 {fmt(f.get('above_mesh_accuracy_p95_m'))} m  compl.obs "
                             f"{fmt(f.get('above_mesh_completeness_observed_pct'), 1)} %  ratio "
                             f"{fmt(f.get('ratio_error_pct'), 2)} % (observed "
                             f"{fmt(f.get('ratio_error_observed_pct'), 2)} %)")
                line += f"  wall {fmt(f.get('process_wall_s'), 1)} s"
                if f.get("simulate_wall_s") is not None:
                    line += f" (sim {f['simulate_wall_s']:.1f} s)"
                if rec["flags"]:
                    line += "  FLAGS " + ",".join(rec["flags"])
            else:
                line += f"SIMULATE FAILED (exit {(rec or {}).get('simulate', {}).get('exit_code')})"
            line += f"  | elapsed {hms(elapsed)} ETA {hms(eta)}"
            print(line, flush=True)


# --------------------------------------------------------------------------------------
# Records, summaries, targets.

def load_records(path):
    recs = {}
    if not os.path.exists(path):
        return recs
    with open(path) as f:
        for i, line in enumerate(f, 1):
            line = line.strip()
            if not line:
                continue
            try:
                r = json.loads(line)
            except ValueError:
                sys.stderr.write(f"warning: {path}:{i}: unreadable record skipped (interrupted write?)\n")
                continue
            try:  # the key from the record's own fields, so a change of the key's format keeps old records
                r["key"] = make_key(r["scene"], r["sea"], r["seed"], r["duration_s"], r["mode"], r["binary"],
                                    r.get("sea_flag", False))
            except (KeyError, TypeError):
                sys.stderr.write(f"warning: {path}:{i}: incomplete record skipped\n")
                continue
            recs[r["key"]] = derive(r)  # the last record of a key wins
    return list(recs.values())


def stat_worst(values, direction):
    return max(values) if direction == "max" else min(values)


def summarise(records, selection):
    groups = []
    for scene in selection["scenes"]:
        for sea in selection["seas"]:
            for mode in selection["modes"]:
                rs = [r for r in records if r["scene"] == scene and r["sea"] == sea and r["mode"] == mode]
                if not rs:
                    continue
                ran = [r for r in rs if r.get("status") == "ran"]
                g = {"scene": scene, "sea": sea, "mode": mode, "duration_s": selection["durations"][scene],
                     "count": len(rs), "ran": len(ran), "simulate_failed": len(rs) - len(ran),
                     "seeds": sorted(r["seed"] for r in rs),
                     "exit_codes": {}, "nonzero_exit": 0, "flags": {}, "tracked_source": {},
                     "below_95_tracked": 0, "figures": {}}
                for r in ran:
                    ec = str(r["reconstruct"]["exit_code"])
                    g["exit_codes"][ec] = g["exit_codes"].get(ec, 0) + 1
                    g["nonzero_exit"] += ec != "0"
                    for fl in r.get("flags", []):
                        g["flags"][fl] = g["flags"].get(fl, 0) + 1
                    src = (r.get("track") or {}).get("source", "none")
                    g["tracked_source"][src] = g["tracked_source"].get(src, 0) + 1
                    tp = r["figures"].get("tracked_pct")
                    if tp is None or tp < TRACKED_MIN_PCT:
                        g["below_95_tracked"] += 1  # unknown tracked share counts as below
                for name, direction in FIGURES.items():
                    vals = [r["figures"].get(name) for r in ran]
                    have = [v for v in vals if isinstance(v, (int, float))]
                    entry = {"n": len(have), "missing": len(vals) - len(have),
                             "median": statistics.median(have) if have else None,
                             "worst": stat_worst(have, direction) if have else None, "worst_is": direction}
                    if have:
                        worst_rec = ran[vals.index(entry["worst"])]
                        entry["worst_seed"] = worst_rec["seed"]
                    g["figures"][name] = entry
                groups.append(g)
    return groups


def mode_consistency(records):
    """Offline runs the same registration stage as online: their ATE should agree."""
    by = {}
    for r in records:
        if r.get("status") == "ran":
            by.setdefault((r["scene"], r["sea"], r["seed"]), {})[r["mode"]] = r["figures"].get("ate_rmse_pct")
    pairs = [(k, v["online"], v["offline"]) for k, v in by.items()
             if isinstance(v.get("online"), (int, float)) and isinstance(v.get("offline"), (int, float))]
    differ = [{"scene": k[0], "sea": k[1], "seed": k[2], "online_ate_pct": a, "offline_ate_pct": b}
              for k, a, b in pairs if abs(a - b) > 1e-6 * max(1.0, abs(a))]
    return {"pairs": len(pairs), "ate_differs": len(differ), "differing": differ}


def check_targets(records, groups, scaled):
    checks = []
    for g in groups:
        ran = [r for r in records if r.get("status") == "ran" and r["scene"] == g["scene"]
               and r["sea"] == g["sea"] and r["mode"] == g["mode"]]
        for t in TARGETS:
            if g["mode"] not in t["modes"] or g["scene"] not in t["limit"]:
                continue
            limit = t["limit"][g["scene"]]
            c = {"target": t["id"], "what": t["what"], "scene": g["scene"], "sea": g["sea"], "mode": g["mode"],
                 "figure": t["figure"], "stat": t["stat"], "op": t["op"], "limit": limit, "n": g["count"]}
            if scaled:
                c.update({"value": None, "result": "not compared (scaled durations)"})
                checks.append(c)
                continue
            direction = FIGURES[t["figure"]]
            bad = float("inf") if direction == "max" else float("-inf")
            vals = [r["figures"].get(t["figure"]) for r in ran]
            missing = sum(1 for v in vals if not isinstance(v, (int, float))) + g["simulate_failed"]
            vals = [v if isinstance(v, (int, float)) else bad for v in vals] + [bad] * g["simulate_failed"]
            if not vals:
                c.update({"value": None, "result": "n/a"})
                checks.append(c)
                continue
            v = statistics.median(vals) if t["stat"] == "median" else stat_worst(vals, direction)
            ok = {"<=": v <= limit, "<": v < limit, ">=": v >= limit, ">": v > limit}[t["op"]]
            c["value"] = None if v in (float("inf"), float("-inf")) else v
            c["missing"] = missing
            c["result"] = "PASS" if ok else "FAIL"
            checks.append(c)
    return checks


def timing_summary(records, selection, missions_per_scene, nproc):
    """Median seconds per mission step and scene, and an estimate of the full run at these
    medians (a scene not measured takes a measured scene of the same duration), plus a
    lower bound from the CPU seconds (as if every core were busy all the time: the wall
    times on a shared machine are inflated by the others' load)."""
    out = {"per_scene": {}, "full_run_estimate_s": None, "full_run_cpu_bound_s": None, "basis": None}
    steps = ["simulate", "online", "offline", "evaluate_online", "evaluate_offline"]

    def med(xs):
        xs = [x for x in xs if isinstance(x, (int, float))]
        return statistics.median(xs) if xs else None

    for scene in selection["all_scenes"]:
        rs = [r for r in records if r["scene"] == scene and r.get("status") == "ran"]
        sims, sim_cpu = {}, {}
        for r in rs:
            sm = r.get("simulate") or {}
            if sm.get("wall_s") is not None:
                sims[(r["sea"], r["seed"])] = sm["wall_s"]
                sim_cpu[(r["sea"], r["seed"])] = (sm.get("user_s") or 0) + (sm.get("sys_s") or 0)
        d = {"simulate_s": med(sims.values()), "simulate_cpu_s": med(sim_cpu.values())}
        for mode in MODES:
            m = [r for r in rs if r["mode"] == mode]
            d[f"{mode}_s"] = med(r["reconstruct"]["wall_s"] for r in m)
            d[f"{mode}_cpu_s"] = med(r["reconstruct"].get("user_s", 0) + r["reconstruct"].get("sys_s", 0) for r in m)
            ev = [r["evaluate"] for r in m if r.get("evaluate")]
            d[f"evaluate_{mode}_s"] = med(e["wall_s"] for e in ev)
            d[f"evaluate_{mode}_cpu_s"] = med((e.get("user_s") or 0) + (e.get("sys_s") or 0)
                                              for e in ev if "user_s" in e)
        out["per_scene"][scene] = d
    total, cpu_total, borrowed = 0.0, 0.0, []
    for scene in selection["all_scenes"]:
        d = out["per_scene"][scene]
        if any(d[f"{x}_s"] is None for x in steps):
            twin = next((o for o in selection["all_scenes"] if o != scene and SCENES[o] == SCENES[scene]
                         and all(out["per_scene"][o][f"{x}_s"] is not None for x in steps)), None)
            if twin is None:
                return out
            borrowed.append(f"{scene} from {twin}")
            d = out["per_scene"][twin]
        total += sum(d[f"{x}_s"] for x in steps) * missions_per_scene
        cpu = [d.get(f"{x}_cpu_s") for x in steps]
        cpu_total = None if cpu_total is None or any(c is None for c in cpu) else \
            cpu_total + sum(cpu) * missions_per_scene
    if not selection["scaled"]:
        out["full_run_estimate_s"] = round(total)
        out["full_run_cpu_bound_s"] = None if cpu_total is None else round(cpu_total / max(1, nproc))
        out["basis"] = (f"medians of these records x {missions_per_scene} missions per scene "
                        f"({len(SEAS)} seas x {DEFAULT_SEED_COUNT} seeds), jobs 1"
                        + (f"; {', '.join(borrowed)} (same duration, not measured)" if borrowed else ""))
    return out


def markdown(results):
    L = []
    w = results["waterline"]
    sel = results["selection"]
    L.append(f"## Robustness benchmark ({results['machine']['date_start']})")
    L.append("")
    L.append(f"- rule: {results['rule']['text']}; seeds {sel['seeds'][0]}..{sel['seeds'][-1]}"
             if sel["seeds"] else f"- rule: {results['rule']['text']}")
    L.append(f"- waterline: `{w['version']}`, commit {w['commit']}{' (dirty tree)' if w['dirty'] else ''}")
    missions = ", ".join(f"{s} {sel['durations'][s]:g} s" for s in sel["scenes"])
    L.append(f"- missions: {missions}; "
             f"seas {', '.join(sel['seas'])}; modes {', '.join(sel['modes'])}; sonar off; default parameters")
    m = results["machine"]
    L.append(f"- machine: {m['nproc']} cores, load average {m['load_avg_start']} at start, "
             f"{m.get('load_avg_end')} at end; jobs {results['jobs']}")
    if not results["sea_support"]["supported"]:
        L.append(f"- **no `simulate --sea` in this build: only `rough` (= the default conditions) ran**")
    if results["scaled"]:
        L.append(f"- **durations scaled by {sel['duration_scale']}: a smoke run, not compared with the targets**")
    if not results["complete"]:
        L.append(f"- partial: {results['records_count']} of {results['expected_count']} records of the "
                 f"selection; the default selection is {results['default_selection_count']} records")
    L.append("")
    if not results["summaries"]:
        L.append("(no records for this selection yet)")
        return "\n".join(L) + "\n"
    L.append("median / worst (worst = max of errors and times, min of tracked share and completeness)")
    L.append("")
    L.append("| scene | sea | mode | n | failed | <95% tracked | tracked % min | ATE % | ATE m | "
             "rejected | p95 above m | compl. obs. % | ratio err % | ratio err obs. % | wall s | RSS MB max |")
    L.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")

    def mw(g, name, nd):
        f = g["figures"][name]
        if f["n"] == 0:
            return "-"
        s = f"{fmt(float(f['median']), nd)} / {fmt(float(f['worst']), nd)}"
        return s + (f" ({f['missing']} n/a)" if f["missing"] else "")

    for g in results["summaries"]:
        tp = g["figures"]["tracked_pct"]
        L.append(f"| {g['scene']} | {g['sea']} | {g['mode']} | {g['count']} | {g['nonzero_exit'] + g['simulate_failed']} "
                 f"| {g['below_95_tracked']} | {fmt(tp['worst'], 1) if tp['n'] else '-'} "
                 f"| {mw(g, 'ate_rmse_pct', 3)} | {mw(g, 'ate_rmse_m', 3)} | {mw(g, 'scans_rejected', 0)} "
                 f"| {mw(g, 'above_mesh_accuracy_p95_m', 3)} | {mw(g, 'above_mesh_completeness_observed_pct', 1)} "
                 f"| {mw(g, 'ratio_error_pct', 2)} | {mw(g, 'ratio_error_observed_pct', 2)} "
                 f"| {mw(g, 'process_wall_s', 1)} "
                 f"| {fmt(g['figures']['peak_rss_mb']['worst'], 0)} |")
    L.append("")
    if results["scaled"]:
        L.append("targets: not compared (scaled durations: a smoke run)")
    else:
        seas = sel["seas"]
        L.append("| target | scene | mode | limit | " + " | ".join(seas) + " |")
        L.append("|---|---|---|---|" + "---|" * len(seas))
        rows = {}
        for c in results["target_checks"]:
            v = "-" if c["value"] is None else fmt(float(c["value"]), 3)
            if c.get("missing"):
                v += f" ({c['missing']} missing)"
            rows.setdefault((c["what"], c["scene"], c["mode"], f"{c['op']} {c['limit']:g}"), {})[c["sea"]] = \
                f"{v} {c['result']}"
        for (what, scene, mode, limit), cells in rows.items():
            L.append(f"| {what} | {scene} | {mode} | {limit} | " + " | ".join(cells.get(s, "") for s in seas) + " |")
    passed = sum(c["result"] == "PASS" for c in results["target_checks"])
    failed = sum(c["result"] == "FAIL" for c in results["target_checks"])
    if not results["scaled"]:
        L.append("")
        L.append(f"targets: {passed} pass, {failed} fail")
    t = results["timing"]
    L.append("")
    L.append("median wall (CPU) seconds per mission:")
    L.append("")
    L.append("| scene | simulate | online | offline | evaluate online | evaluate offline |")
    L.append("|---|---|---|---|---|---|")
    for scene, d in t["per_scene"].items():
        if any(v is not None for v in d.values()):
            L.append(f"| {scene} | " + " | ".join(
                f"{fmt(d[x + '_s'], 1)} ({fmt(d.get(x + '_cpu_s'), 1)})"
                for x in ("simulate", "online", "offline", "evaluate_online", "evaluate_offline")) + " |")
    if t["full_run_estimate_s"]:
        L.append("")
        L.append(f"full run estimate: {hms(t['full_run_estimate_s'])} at these wall times; CPU-bound "
                 f"{hms(t['full_run_cpu_bound_s'])} on an idle machine ({t['basis']})")
    mc = results["mode_consistency"]
    if mc["pairs"]:
        L.append("")
        L.append(f"online vs offline ATE (same registration stage): {mc['pairs']} missions, "
                 f"{mc['ate_differs']} differ" + ("".join(
                     f"; {d['scene']} {d['sea']} seed {d['seed']}: {d['online_ate_pct']:.4f} vs "
                     f"{d['offline_ate_pct']:.4f} %" for d in mc["differing"][:5])))
    flagged = [r for r in results["records"] if r.get("flags")]
    if flagged:
        L.append("")
        L.append("flagged missions:")
        for r in flagged:
            f = r.get("figures", {})
            L.append(f"- {r['scene']} {r['sea']} seed {r['seed']} {r['mode']}: exit "
                     f"{r['reconstruct']['exit_code']}, ATE {fmt(f.get('ate_rmse_pct'))} %, tracked "
                     f"{fmt(f.get('tracked_pct'), 1)} %: {', '.join(r['flags'])}")
    return "\n".join(L) + "\n"


def write_atomic(path, text):
    d = os.path.dirname(os.path.abspath(path))
    os.makedirs(d, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=d, prefix=".tmp-" + os.path.basename(path))
    with os.fdopen(fd, "w") as f:
        f.write(text)
    os.replace(tmp, path)


# --------------------------------------------------------------------------------------

def parse_list(value, allowed, what):
    items = [x.strip() for x in value.split(",") if x.strip()]
    bad = [x for x in items if x not in allowed]
    if bad or not items:
        raise SystemExit(f"error: --{what}: unknown {bad} (choose from {', '.join(allowed)})")
    return [x for x in allowed if x in items]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cli", default=os.path.join(ROOT, "build", "release", "bin", "waterline-cli"),
                    help="waterline-cli to measure (default: build/release/bin/waterline-cli of the repo)")
    ap.add_argument("--work", default=os.path.join(tempfile.gettempdir(), "wl-robustness"),
                    help="work folder: missions, results, per-run logs, records.jsonl "
                         "(default: $TMPDIR/wl-robustness, else /tmp/wl-robustness: a fixed name, so a rerun resumes)")
    ap.add_argument("--records", help="records file (JSONL, appended; default WORK/records.jsonl)")
    ap.add_argument("--out", help="results JSON (default bench/results/robustness.json; a run with "
                                  "--duration-scale != 1 defaults to bench/results/robustness_scaled.json)")
    ap.add_argument("--markdown", help="also write the markdown summary to this file")
    ap.add_argument("--scenes", default=",".join(SCENES), help="comma list (default: all: %(default)s)")
    ap.add_argument("--seas", default=",".join(SEAS), help="comma list (default: all: %(default)s)")
    ap.add_argument("--modes", default=",".join(MODES), help="comma list (default: both: %(default)s)")
    ap.add_argument("--seeds", type=int, default=DEFAULT_SEED_COUNT, help="N: the first N seeds of the rule")
    ap.add_argument("--seed-base", type=int, default=SEED_BASE,
                    help="B: seeds B + k (default %(default)s). Another B (30000, 31000, ...) is a "
                         "hold-out family for a change judged on the default one; it must not "
                         "reach the tuning seeds 1-12")
    ap.add_argument("--duration-scale", type=float, default=1.0,
                    help="scale the mission durations (smoke runs only: never compared with the targets)")
    ap.add_argument("--jobs", type=int, default=1, help="missions in parallel (default 1: each reconstruct "
                                                       "uses every core; more makes times incomparable)")
    ap.add_argument("--keep", action="store_true", help="keep missions and result folders")
    ap.add_argument("--timeout", type=float, default=1800.0, help="seconds per process before SIGTERM")
    ap.add_argument("--summarise-only", action="store_true", help="rebuild the results JSON from the records")
    a = ap.parse_args()

    scenes = parse_list(a.scenes, list(SCENES), "scenes")
    seas = parse_list(a.seas, SEAS, "seas")
    modes = parse_list(a.modes, MODES, "modes")
    if a.seeds < 1 or a.jobs < 1 or a.duration_scale <= 0:
        raise SystemExit("error: --seeds and --jobs must be >= 1, --duration-scale > 0")
    scaled = abs(a.duration_scale - 1.0) > 1e-12
    a.cli = os.path.abspath(a.cli)
    a.work = os.path.abspath(a.work)
    os.makedirs(a.work, exist_ok=True)
    records_path = os.path.abspath(a.records or os.path.join(a.work, "records.jsonl"))
    out_path = a.out or os.path.join(ROOT, "bench", "results",
                                     "robustness_scaled.json" if scaled else "robustness.json")
    durations = {s: round(SCENES[s] * a.duration_scale, 1) for s in SCENES}
    if a.seed_base <= 12:
        raise SystemExit("error: --seed-base must be above the tuning seeds 1-12")
    seeds = seeds_of_rule(a.seeds, a.seed_base)
    rule = {"text": seed_rule_text(a.seeds, a.seed_base), "seed_base": a.seed_base, "n": a.seeds, "seeds": seeds,
            "excluded": "seeds 1-12 (tuning)"}

    lock_file = open(os.path.join(a.work, ".lock"), "w")
    try:
        fcntl.flock(lock_file, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        raise SystemExit(f"error: another run_robustness.py uses {a.work}")

    machine = {"nproc": os.cpu_count(), "affinity": len(os.sched_getaffinity(0)),
               "load_avg_start": [round(x, 2) for x in os.getloadavg()], "date_start": now_iso(),
               "hostname": socket.gethostname(), "python": platform_mod.python_version(),
               "kernel": platform_mod.release()}
    print(f"robustness benchmark: {rule['text']}")
    print(f"  seeds: {seeds}")

    cli_ok = os.access(a.cli, os.X_OK)
    if cli_ok:
        ident = binary_identity(a.cli)
        sea = sea_support(a.cli)
    elif a.summarise_only:
        ident, sea = None, None
    else:
        raise SystemExit(f"error: no executable {a.cli}: build it (cmake --build <dir> --target waterline-cli) "
                         f"or pass --cli PATH")

    all_records = load_records(records_path)
    if ident is None:  # --summarise-only without the binary: the identity of the latest record
        ran = sorted((r for r in all_records if r.get("status") == "ran"), key=lambda r: r.get("finished", ""))
        if not ran:
            raise SystemExit(f"error: no records in {records_path}")
        b = ran[-1]["binary"]
        ident = dict(b, cli=None, binary_mtime=None, stale_warning=None)
        sea = {"supported": ran[-1].get("sea_flag", False), "names_in_help": []}
    print(f"  waterline: {ident['version']}, commit {ident['commit']}"
          f"{' (dirty tree, binary sha256 ' + ident['sha256'][:16] + ')' if ident.get('dirty') else ''}"
          f"\n  cli: {ident.get('cli')}\n  work: {a.work}\n  records: {records_path}")
    if ident.get("stale_warning"):
        loud(ident["stale_warning"])

    sea_info = {"supported": sea["supported"], "names_in_help": sea["names_in_help"], "requested": seas,
                "skipped": [], "note": None}
    if not sea["supported"]:
        sea_info["skipped"] = [s for s in seas if s != "rough"]
        sea_info["note"] = ("this waterline-cli has no `simulate --sea`: only `rough` can run, simulated "
                            "without the flag (= the simulator's default conditions, today's only sea state)")
        loud("NO `simulate --sea` IN THIS BUILD: only `rough` (= today's default conditions) can run"
             + (f"; SKIPPING {', '.join(sea_info['skipped'])}" if sea_info["skipped"] else "")
             + ". Recorded as sea_flag=false.")
        seas = [s for s in seas if s == "rough"]
    elif set(sea["names_in_help"]) != set(SEAS):
        loud(f"`simulate --help` mentions --sea but not all of {SEAS} (found {sea['names_in_help']}); trying anyway")

    selection = {"scenes": scenes, "seas": seas, "modes": modes, "seeds": seeds, "duration_scale": a.duration_scale,
                 "durations": durations, "scaled": scaled, "all_scenes": list(SCENES)}
    procs = Processes()
    bench = Bench(a, ident, sea, procs, records_path)
    want_keys = {}
    for k, seed in enumerate(seeds):
        for scene in scenes:
            for s in seas:
                for mode in modes:
                    want_keys[bench.record_key(scene, s, seed, durations[scene], mode)] = (scene, s, k, seed, mode)
    done = {r["key"] for r in all_records if r.get("status") == "ran"}
    bench.done_keys = set(done)

    interrupted = False
    if not a.summarise_only:
        # Seed-major order: an interrupted run has every group at a similar seed count.
        units = []
        for k, seed in enumerate(seeds):
            for scene in scenes:
                for s in seas:
                    todo = [m for m in modes if bench.record_key(scene, s, seed, durations[scene], m) not in done]
                    if todo:
                        units.append((scene, s, k, seed, durations[scene], todo))
        n_todo = sum(len(u[5]) for u in units)
        print(f"  {len(want_keys)} records in the selection, {len(want_keys) - n_todo} already recorded, "
              f"{n_todo} to run (jobs {a.jobs}, durations {', '.join(f'{s} {durations[s]:g} s' for s in scenes)})")
        if scaled:
            loud(f"durations scaled by {a.duration_scale}: a smoke run, never compared with the targets")
        if a.jobs > 1:
            loud(f"--jobs {a.jobs}: missions share the cores, so wall times are not comparable with jobs 1")
        bench.progress["total"] = n_todo
        bench.progress["todo_left"] = [(u[0], m, u[4]) for u in units for m in u[5]]
        signal.signal(signal.SIGINT, procs.on_signal)
        signal.signal(signal.SIGTERM, procs.on_signal)
        with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as ex:
            futures = [ex.submit(bench.run_unit, u) for u in units]
            pending = set(futures)
            while pending:
                finished, pending = concurrent.futures.wait(pending, timeout=0.5)
                for fu in finished:
                    if not fu.cancelled() and fu.exception() is not None:
                        procs.stop.set()
                        for p in pending:
                            p.cancel()
                        raise fu.exception()
                if procs.stop.is_set():
                    for p in pending:
                        p.cancel()
        interrupted = procs.stop.is_set()
        all_records = load_records(records_path)

    recs = [r for r in all_records if r.get("key") in want_keys]
    recs.sort(key=lambda r: (scenes.index(r["scene"]), seas.index(r["sea"]), r["seed"], modes.index(r["mode"])))
    machine["load_avg_end"] = [round(x, 2) for x in os.getloadavg()]
    machine["date_end"] = now_iso()
    finished = sorted(r.get("finished", "") for r in recs if r.get("finished"))
    machine["records_finished"] = [finished[0], finished[-1]] if finished else None
    if a.summarise_only:
        machine["note"] = ("--summarise-only: the dates and load averages above are of the summary; each "
                           "record has its own finished time and load_avg_start")
    groups = summarise(recs, selection)
    default_count = len(SCENES) * len(SEAS) * DEFAULT_SEED_COUNT * len(MODES)
    complete_default = (not scaled and a.seed_base == SEED_BASE and a.seeds >= DEFAULT_SEED_COUNT and set(scenes) == set(SCENES)
                        and set(seas) == set(SEAS) and set(modes) == set(MODES) and len(recs) == len(want_keys))
    results = {
        "benchmark": "robustness", "format": FORMAT_VERSION,
        "rule": rule, "selection": selection, "scaled": scaled,
        "complete": len(recs) == len(want_keys), "complete_default_selection": complete_default,
        "records_count": len(recs), "expected_count": len(want_keys), "default_selection_count": default_count,
        "interrupted": interrupted, "sea_support": sea_info, "machine": machine,
        "waterline": {x: ident.get(x) for x in ("version", "commit", "dirty", "sha256", "cli", "binary_mtime", "key")},
        "commands": {"simulate": "waterline-cli simulate --scene S --duration D --seed N --sonar off --out M"
                                 + (" --sea SEA" if sea["supported"] else ""),
                     "online": "waterline-cli reconstruct M --out R_on --mode online",
                     "offline": "waterline-cli reconstruct M --out R_off --mode offline (fresh folder)",
                     "evaluate": "waterline-cli evaluate R --truth M"},
        "jobs": a.jobs, "tracked_threshold_pct": TRACKED_MIN_PCT, "targets": TARGETS,
        "records": recs, "summaries": groups,
        "target_checks": check_targets(recs, groups, scaled),
        "mode_consistency": mode_consistency(recs),
        "timing": timing_summary(recs, selection, len(SEAS) * DEFAULT_SEED_COUNT, os.cpu_count() or 1),
        "records_file": records_path, "work": a.work,
    }
    md = markdown(results)
    print()
    print(md)
    if interrupted:
        print(f"interrupted: {len(recs)} records kept in {records_path}; rerun the same command to resume "
              f"(the results JSON was not written; --summarise-only writes it from the records)")
        return 130
    write_atomic(out_path, json.dumps(results, indent=1, sort_keys=False) + "\n")
    print(f"results: {out_path}")
    if a.markdown:
        write_atomic(a.markdown, md)
        print(f"markdown: {a.markdown}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
