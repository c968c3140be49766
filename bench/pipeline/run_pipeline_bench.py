#!/usr/bin/env python3
"""Accuracy, speed and memory of the reconstruction, stdlib only.

Simulates jetty 180 s, platform 60 s, boat 60 s (fixed seeds, sonar off), runs
`reconstruct --mode online` at s=0.18/dt=1, s=0.18/dt=0.1, s=0.30/dt=1 and one offline
run (jetty s=0.18/dt=1, for peak memory), runs `evaluate`, and writes
bench/results/pipeline.json with ATE % of path length, registration wall time and peak
RSS per run. Usage: run_pipeline_bench.py [--cli build/pipeline/bin/waterline-cli]
[--work /tmp/wl-bench-pipeline] [--quick] (--quick: 20 s missions, dt=1 only).
"""
import argparse, json, os, subprocess, sys, time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
MISSIONS = [("jetty", 180, 1), ("platform", 60, 2), ("boat", 60, 3)]
SETTINGS = [(0.18, 1.0), (0.18, 0.1), (0.30, 1.0)]
TARGETS = {"ate_pct": {"jetty": 0.25, "platform": 0.5, "boat": 0.5, "jetty_s0.3": 0.5},
           "registration_s": {"jetty_s0.3_dt1": 3.0, "jetty_s0.18_dt1": 6.0, "jetty_s0.18_dt0.1": 180.0},
           "offline_peak_rss_mb": 2048}


def run(cmd):
    t0 = time.monotonic()
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if p.returncode != 0:
        sys.stderr.write(" ".join(cmd) + "\n" + p.stderr[-2000:])
    return p.returncode, time.monotonic() - t0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", default=os.path.join(ROOT, "build", "pipeline", "bin", "waterline-cli"))
    ap.add_argument("--work", default="/tmp/wl-bench-pipeline")
    ap.add_argument("--quick", action="store_true")
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    results = {"runs": [], "targets": TARGETS, "quick": a.quick}
    for scene, dur, seed in MISSIONS:
        if a.quick:
            dur = 20
        mission = os.path.join(a.work, f"{scene}{dur}_seed{seed}")
        if not os.path.exists(os.path.join(mission, "mission.json")):
            rc, wall = run([a.cli, "simulate", "--scene", scene, "--duration", str(dur), "--seed", str(seed),
                            "--sonar", "off", "--out", mission])
            if rc != 0:
                continue
        runs = [(s, dt, "online") for s, dt in SETTINGS if not (a.quick and dt < 1)]
        if scene == "jetty":
            runs.append((0.18, 1.0, "offline"))
        for s, dt, mode in runs:
            out = os.path.join(a.work, f"{scene}_s{s}_dt{dt}_{mode}")
            rc, wall = run([a.cli, "reconstruct", mission, "--out", out, "--mode", mode, "--no-cache",
                            "--cell-size", str(s), "--dt", str(dt)])
            entry = {"scene": scene, "duration_s": dur, "seed": seed, "cell_size_m": s, "dt_s": dt,
                     "mode": mode, "exit_code": rc, "process_wall_s": wall}
            if rc == 0:
                rep = json.load(open(os.path.join(out, "report.json")))
                entry.update({"registration_wall_s": rep["stages"]["registration"]["wall_s"],
                              "peak_rss_mb": rep["peak_rss_mb"], "scans": rep["scans"], "icp": rep["icp"]})
                if "dense" in rep["stages"]:
                    entry["dense_wall_s"] = rep["stages"]["dense"]["wall_s"]
                rc2, _ = run([a.cli, "evaluate", out, "--truth", mission])
                mpath = os.path.join(out, "metrics.json")
                if rc2 == 0 and os.path.exists(mpath):
                    m = json.load(open(mpath))
                    entry.update({k: m.get(k) for k in ("ate_rmse_m", "ate_rmse_pct", "rpe_trans_pct")})
            results["runs"].append(entry)
            print(json.dumps(entry), flush=True)
    os.makedirs(os.path.join(ROOT, "bench", "results"), exist_ok=True)
    with open(os.path.join(ROOT, "bench", "results", "pipeline.json.tmp"), "w") as f:
        json.dump(results, f, indent=1)
    os.replace(os.path.join(ROOT, "bench", "results", "pipeline.json.tmp"),
               os.path.join(ROOT, "bench", "results", "pipeline.json"))


if __name__ == "__main__":
    main()
