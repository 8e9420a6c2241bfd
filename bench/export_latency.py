#!/usr/bin/env python3
"""Per-export translation latency over a folder of real GPU Coder exports (a benchmark, not a test).

For every export folder under DIR, runs `gc2cl translate EXPORT -o OUT` with verification off
(--no-check) and on (the default: every .cl built on the OpenCL device, every .cpp compiled),
interleaved, --runs times each, one process per run. The verified run is measured four ways:
"cold", with the verification cache (GC2CL_CACHE_DIR/verify) emptied and a fresh PoCL program
cache (POCL_CACHE_DIR), as after a change to every file; "warm", PoCL's cache filled and the
verification cache off (GC2CL_VERIFY_CACHE=0: every build runs); "cached", the verification cache
the cold run filled; "cached_cold_pocl", the same with a fresh PoCL cache. The rest of gc2cl's
cache (the parsed ruleset, the precompiled helper header) does not depend on the export and is warm;
--first-run adds "first", with both caches empty (a machine's first translation). With
--compare OLD_GC2CL the same runs of another gc2cl binary are interleaved with them (before
and after a change, side by side). Prints per export and in total the medians and the ratios
default/--no-check, and writes the figures as JSON with --json (with the CPU time, user + sys, of
each kind as KIND_cpu_s: on a loaded machine the wall clock of a 20 ms process is mostly waiting
for a core). Optionally times hipify-perl -quiet-warnings on the same .cu files, one process per
file as it is run. Extra gc2cl options (e.g. --jobs 2) go after --.

  bench/export_latency.py --gc2cl build/release/engine/gc2cl DIR [--runs 5] [--json F]
                          [--compare OLD_GC2CL] [--hipify PATH] [--only NN,NN] [--first-run]
                          [--no-check-only | --cached-only] [-- OPTIONS]
"""
import argparse
import json
import os
import resource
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


CPU = {}  # key -> CPU seconds (user + sys of the process and its children) per run


def timed(cmd, env=None, cpu=None):
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    wall = time.perf_counter() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    if cpu is not None:
        cpu.append(r1.ru_utime - r0.ru_utime + r1.ru_stime - r0.ru_stime)
    return wall


def measure(t, key, binary, export, out, extra, env):
    shutil.rmtree(out, ignore_errors=True)
    t.setdefault(key, []).append(timed([binary, "translate", export, "-o", out, "--quiet"] + extra, env,
                                       t.setdefault(key + "_cpu", [])))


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
    ap.add_argument("--cached-only", action="store_true",
                    help="time --no-check and the cached kinds only (the verification cache filled once)")
    ap.add_argument("--no-check-only", action="store_true",
                    help="time only --no-check (and hipify-perl): the translation without builds")
    ap.add_argument("extra", nargs="*")
    a = ap.parse_args()
    load0 = open("/proc/loadavg").read().split()[:3]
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
                    measure({}, "fill", binary, export, out, a.extra + (["--no-check"] if a.no_check_only else []), env)
                measure(t, p + "no_check", binary, export, out, a.extra + ["--no-check"], env)
                if a.no_check_only:
                    continue
                if a.cached_only:  # the fill run above filled the verification cache
                    measure(t, p + "cached", binary, export, out, a.extra, env)
                    cold_pocl = os.path.join(work, "cold-pocl")
                    shutil.rmtree(cold_pocl, ignore_errors=True)
                    measure(t, p + "cached_cold_pocl", binary, export, out, a.extra,
                            dict(env, POCL_CACHE_DIR=cold_pocl))
                    continue
                # cold: nothing of this export in any cache (the verification cache emptied, a
                # fresh PoCL cache); it fills the verification cache for "cached" below.
                cold_pocl = os.path.join(work, "cold-pocl")
                shutil.rmtree(cold_pocl, ignore_errors=True)
                shutil.rmtree(os.path.join(env["GC2CL_CACHE_DIR"], "verify"), ignore_errors=True)
                measure(t, p + "cold", binary, export, out, a.extra, dict(env, POCL_CACHE_DIR=cold_pocl))
                if a.first_run:
                    first = {"POCL_CACHE_DIR": os.path.join(work, "first-pocl"),
                             "GC2CL_CACHE_DIR": os.path.join(work, "first-gc2cl")}
                    for d in first.values():
                        shutil.rmtree(d, ignore_errors=True)
                    measure(t, p + "first", binary, export, out, a.extra, dict(os.environ, **first))
                # warm: PoCL's program cache filled, no verification cache (every build runs)
                measure(t, p + "warm", binary, export, out, a.extra, dict(env, GC2CL_VERIFY_CACHE="0"))
                # cached: the verification cache filled by the cold run; PoCL's cache warm, then cold
                measure(t, p + "cached", binary, export, out, a.extra, env)
                shutil.rmtree(cold_pocl, ignore_errors=True)
                measure(t, p + "cached_cold_pocl", binary, export, out, a.extra, dict(env, POCL_CACHE_DIR=cold_pocl))
            if a.hipify:
                cpu = []
                t.setdefault("hipify", []).append(sum(timed([a.hipify, "-quiet-warnings", f], cpu=cpu) for f in cus))
                t.setdefault("hipify_cpu", []).append(sum(cpu))
        med = {k: statistics.median(v) for k, v in t.items() if v}
        row = {"export": name, "cu_lines": lines_of(cus), **{k + "_s": round(v, 4) for k, v in med.items()}}
        for p, _ in binaries:
            if "hipify" in med:
                row[p + "hipify_over_no_check"] = round(med["hipify"] / med[p + "no_check"], 2)
                row[p + "hipify_over_no_check_cpu"] = round(med["hipify_cpu"] / max(med[p + "no_check_cpu"], 1e-4), 2)
            for k in ("cold", "warm", "cached", "cached_cold_pocl", "first"):
                if p + k in med and p + k + "_over_no_check" not in row:
                    row[p + k + "_over_no_check"] = round(med[p + k] / med[p + "no_check"], 2)
        rows.append(row)
        text = "%-40s %6d lines" % (name[:40], row["cu_lines"])
        for p, _ in binaries:
            text += "  %s--no-check %.3f" % (p, med[p + "no_check"])
            if p + "cached" in med and p + "cold" not in med:
                text += " cached %.3f (%.1fx) cached/cold PoCL %.3f (%.1fx)" % (
                    med[p + "cached"], row[p + "cached_over_no_check"], med[p + "cached_cold_pocl"],
                    row[p + "cached_cold_pocl_over_no_check"])
            if p + "cold" in med:
                text += " cold %.3f (%.1fx) warm %.3f (%.1fx) cached %.3f (%.1fx) cached/cold PoCL %.3f (%.1fx)" % (
                    med[p + "cold"], row[p + "cold_over_no_check"], med[p + "warm"], row[p + "warm_over_no_check"],
                    med[p + "cached"], row[p + "cached_over_no_check"], med[p + "cached_cold_pocl"],
                    row[p + "cached_cold_pocl_over_no_check"])
            if p + "first" in med:
                text += " first %.3f" % med[p + "first"]
        if "hipify" in med:
            text += "  hipify %.3f s (%.1fx --no-check; CPU %.3f / %.3f s, %.1fx)" % (
                med["hipify"], row["hipify_over_no_check"], med["hipify_cpu"], med["no_check_cpu"],
                row["hipify_over_no_check_cpu"])
        print(text, flush=True)
    if a.no_check_only:
        kinds = ("no_check",)
    elif a.cached_only:
        kinds = ("no_check", "cached", "cached_cold_pocl")
    else:
        kinds = ("no_check", "cold", "warm", "cached", "cached_cold_pocl") + (("first",) if a.first_run else ())
    keys = [p + k for p, _ in binaries for k in kinds] + (["hipify"] if a.hipify else [])
    tot = {k: round(sum(r[k + "_s"] for r in rows), 4) for k in keys}
    lines = sum(r["cu_lines"] for r in rows)
    for p, _ in binaries:
        text = "total %s: %d lines; --no-check %.2f s (%.0f lines/s)" % (
            p or "new", lines, tot[p + "no_check"], lines / tot[p + "no_check"])
        for k in ("cold", "warm", "cached", "cached_cold_pocl"):
            if p + k in tot:
                text += ", %s %.2f s (%.1fx)" % (k, tot[p + k], tot[p + k] / tot[p + "no_check"])
        print(text + (", first %.2f s" % tot[p + "first"] if p + "first" in tot else ""))
    if a.hipify:
        ratios = sorted(r["hipify_over_no_check"] for r in rows)
        cpu = sorted(r["hipify_over_no_check_cpu"] for r in rows)
        print("hipify-perl: %.2f s (%.0f lines/s); per export hipify / --no-check: median %.1fx, min %.1fx"
              "; CPU time: median %.1fx, min %.1fx" % (
                  tot["hipify"], lines / tot["hipify"], statistics.median(ratios), ratios[0],
                  statistics.median(cpu), cpu[0]))
    load = open("/proc/loadavg").read().split()[:3]
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"runs": a.runs, "options": a.extra, "load_at_start": load0, "load_at_end": load, "exports": rows,
                       "total": tot, "cu_lines": lines}, f, indent=1)
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
