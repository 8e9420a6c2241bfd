#!/usr/bin/env python3
"""Per-export translation latency over a folder of real GPU Coder exports (a benchmark, not a test).

For every export folder under DIR, runs `gc2cl translate EXPORT -o OUT` with verification off
(--no-check) and on (the default: every .cl built on the OpenCL device, every .cpp compiled),
interleaved, --runs times each, one process per run. The verified run is measured twice: "cold",
with a fresh PoCL program cache (POCL_CACHE_DIR) per run, as after any change to the kernels, and
"warm", with a cache the run before filled. gc2cl's own cache (GC2CL_CACHE_DIR: the parsed
ruleset, the precompiled helper header) does not depend on the export and is warm in both;
--first-run adds "first", with both caches empty (a machine's first translation). With
--compare OLD_GC2CL the same three runs of another gc2cl binary are interleaved with them (before
and after a change, side by side). Prints per export and in total the medians and the ratios
default/--no-check, and writes the figures as JSON with --json. Optionally times hipify-perl
-quiet-warnings on the same .cu files. Extra gc2cl options (e.g. --jobs 2) go after --.

  bench/export_latency.py --gc2cl build/release/engine/gc2cl DIR [--runs 5] [--json F]
                          [--compare OLD_GC2CL] [--hipify PATH] [--only NN,NN] [--first-run]
                          [-- OPTIONS]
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


def measure(t, key, binary, export, out, extra, env):
    shutil.rmtree(out, ignore_errors=True)
    t.setdefault(key, []).append(timed([binary, "translate", export, "-o", out, "--quiet"] + extra, env))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dir")
    ap.add_argument("--gc2cl", required=True)
    ap.add_argument("--compare", default="")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--json")
    ap.add_argument("--hipify", default="")
    ap.add_argument("--only", default="", help="comma-separated export name prefixes")
    ap.add_argument("--first-run", action="store_true")
    ap.add_argument("extra", nargs="*")
    a = ap.parse_args()
    work = tempfile.mkdtemp(prefix="gc2cl-latency-")
    binaries = [("", a.gc2cl)] + ([("old_", a.compare)] if a.compare else [])
    warm = {p: {"POCL_CACHE_DIR": os.path.join(work, p + "warm-pocl"),
                "GC2CL_CACHE_DIR": os.path.join(work, p + "warm-gc2cl")} for p, _ in binaries}
    only = [x for x in a.only.split(",") if x]
    rows = []
    for export in exports_under(a.dir):
        name = os.path.basename(export)
        if only and not any(name.startswith(o) for o in only):
            continue
        cus = cu_files(export)
        t = {}
        out = os.path.join(work, "out")
        for run in range(a.runs):
            for p, binary in binaries:
                env = dict(os.environ, **warm[p])
                if run == 0:  # fill the caches once before the first measurement
                    measure({}, "fill", binary, export, out, a.extra, env)
                measure(t, p + "no_check", binary, export, out, a.extra + ["--no-check"], env)
                cold_pocl = os.path.join(work, "cold-pocl")
                shutil.rmtree(cold_pocl, ignore_errors=True)
                measure(t, p + "cold", binary, export, out, a.extra, dict(env, POCL_CACHE_DIR=cold_pocl))
                if a.first_run:
                    first = {"POCL_CACHE_DIR": os.path.join(work, "first-pocl"),
                             "GC2CL_CACHE_DIR": os.path.join(work, "first-gc2cl")}
                    for d in first.values():
                        shutil.rmtree(d, ignore_errors=True)
                    measure(t, p + "first", binary, export, out, a.extra, dict(os.environ, **first))
                measure(t, p + "warm", binary, export, out, a.extra, env)
            if a.hipify:
                t.setdefault("hipify", []).append(sum(timed([a.hipify, "-quiet-warnings", f]) for f in cus))
        med = {k: statistics.median(v) for k, v in t.items() if v}
        row = {"export": name, "cu_lines": lines_of(cus), **{k + "_s": round(v, 4) for k, v in med.items()}}
        for p, _ in binaries:
            for k in ("cold", "warm", "first"):
                if p + k in med:
                    row[p + k + "_over_no_check"] = round(med[p + k] / med[p + "no_check"], 2)
        rows.append(row)
        text = "%-40s %6d lines" % (name[:40], row["cu_lines"])
        for p, _ in binaries:
            text += "  %s--no-check %.3f cold %.3f (%.1fx) warm %.3f (%.1fx)" % (
                p, med[p + "no_check"], med[p + "cold"], row[p + "cold_over_no_check"], med[p + "warm"],
                row[p + "warm_over_no_check"])
            if p + "first" in med:
                text += " first %.3f" % med[p + "first"]
        if "hipify" in med:
            text += "  hipify %.3f s" % med["hipify"]
        print(text, flush=True)
    kinds = ("no_check", "cold", "warm") + (("first",) if a.first_run else ())
    keys = [p + k for p, _ in binaries for k in kinds] + (["hipify"] if a.hipify else [])
    tot = {k: round(sum(r[k + "_s"] for r in rows), 4) for k in keys}
    lines = sum(r["cu_lines"] for r in rows)
    for p, _ in binaries:
        print("total %s: %d lines; --no-check %.2f s (%.0f lines/s), cold %.2f s (%.1fx), warm %.2f s (%.1fx)" % (
            p or "new", lines, tot[p + "no_check"], lines / tot[p + "no_check"], tot[p + "cold"],
            tot[p + "cold"] / tot[p + "no_check"], tot[p + "warm"], tot[p + "warm"] / tot[p + "no_check"])
              + (", first %.2f s" % tot[p + "first"] if a.first_run else ""))
    if a.hipify:
        print("hipify-perl: %.2f s (%.0f lines/s)" % (tot["hipify"], lines / tot["hipify"]))
    load = open("/proc/loadavg").read().split()[:3]
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"runs": a.runs, "options": a.extra, "load_at_end": load, "exports": rows,
                       "total": tot, "cu_lines": lines}, f, indent=1)
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
