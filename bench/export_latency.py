#!/usr/bin/env python3
"""Per-export translation latency over a folder of real GPU Coder exports (a benchmark, not a test).

For every export folder under DIR, runs `gc2cl translate EXPORT -o OUT` with verification off
(--no-check) and on (the default: every .cl built on the OpenCL device, every .cpp compiled),
interleaved, --runs times each, one process per run. The verified run is measured twice: with a
cold PoCL program cache (a fresh POCL_CACHE_DIR per run) and a warm one (a cache the run before
filled). Prints per export and in total the medians and the ratios default/--no-check, and writes
the figures as JSON with --json. Optionally times hipify-perl -quiet-warnings on the same .cu files.

  bench/export_latency.py --gc2cl build/release/engine/gc2cl DIR [--runs 5] [--json F]
                          [--hipify PATH]
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import tempfile
import time


def exports_under(root):
    return [os.path.join(root, n) for n in sorted(os.listdir(root)) if os.path.isdir(os.path.join(root, n))]


def cu_files(export):
    out = []
    for dirpath, _, files in os.walk(export):
        out += [os.path.join(dirpath, f) for f in sorted(files) if f.endswith(".cu")]
    return out


def lines_of(files):
    return sum(sum(1 for _ in open(f, "rb")) for f in files)


def timed(cmd, env=None):
    t0 = time.perf_counter()
    subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    return time.perf_counter() - t0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dir")
    ap.add_argument("--gc2cl", required=True)
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--json")
    ap.add_argument("--hipify", default="")
    a = ap.parse_args()
    work = tempfile.mkdtemp(prefix="gc2cl-latency-")
    warm_cache = os.path.join(work, "warm-cache")
    rows = []
    for export in exports_under(a.dir):
        name = os.path.basename(export)
        cus = cu_files(export)
        t = {"no_check": [], "cold": [], "warm": [], "hipify": []}
        out = os.path.join(work, "out")
        for run in range(a.runs):
            shutil.rmtree(out, ignore_errors=True)
            t["no_check"].append(timed([a.gc2cl, "translate", export, "-o", out, "--no-check", "--quiet"]))
            shutil.rmtree(out, ignore_errors=True)
            cold = os.path.join(work, "cold-%d" % run)
            t["cold"].append(timed([a.gc2cl, "translate", export, "-o", out, "--quiet"],
                                   dict(os.environ, POCL_CACHE_DIR=cold)))
            shutil.rmtree(cold, ignore_errors=True)
            shutil.rmtree(out, ignore_errors=True)
            env = dict(os.environ, POCL_CACHE_DIR=warm_cache)
            if run == 0:  # fill the cache once before the first warm measurement
                timed([a.gc2cl, "translate", export, "-o", out, "--quiet"], env)
                shutil.rmtree(out, ignore_errors=True)
            t["warm"].append(timed([a.gc2cl, "translate", export, "-o", out, "--quiet"], env))
            if a.hipify:
                t["hipify"].append(sum(timed([a.hipify, "-quiet-warnings", f]) for f in cus))
        med = {k: statistics.median(v) for k, v in t.items() if v}
        row = {"export": name, "cu_lines": lines_of(cus), **{k + "_s": round(v, 4) for k, v in med.items()}}
        row["cold_over_no_check"] = round(med["cold"] / med["no_check"], 2)
        row["warm_over_no_check"] = round(med["warm"] / med["no_check"], 2)
        rows.append(row)
        print("%-60s %6d lines  --no-check %.3f s  cold %.3f s (%.1fx)  warm %.3f s (%.1fx)%s" % (
            name[:60], row["cu_lines"], med["no_check"], med["cold"], row["cold_over_no_check"],
            med["warm"], row["warm_over_no_check"],
            "  hipify %.3f s" % med["hipify"] if "hipify" in med else ""), flush=True)
    tot = {k: sum(r[k + "_s"] for r in rows) for k in ("no_check", "cold", "warm")}
    lines = sum(r["cu_lines"] for r in rows)
    print("total: %d lines; --no-check %.2f s (%.0f lines/s), cold %.2f s (%.1fx), warm %.2f s (%.1fx)" % (
        lines, tot["no_check"], lines / tot["no_check"], tot["cold"], tot["cold"] / tot["no_check"],
        tot["warm"], tot["warm"] / tot["no_check"]))
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"runs": a.runs, "exports": rows, "total": tot, "cu_lines": lines}, f, indent=1)
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
