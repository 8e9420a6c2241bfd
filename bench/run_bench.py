#!/usr/bin/env python3
"""Throughput benchmark of `gc2cl translate` (a benchmark, not a test).

Generates synthetic GPU-Coder-style exports (bench/gen_export.py) of each size, then runs
`gc2cl translate EXPORT -o OUT` --runs times per size with the full GPU Coder ruleset (or
--ruleset DIR) and every diagnostic on (printed to a file), a fresh OUT each run. Reports the median
wall-clock time and the median CPU time (user+sys of the single-threaded gc2cl process) with the
lines/s each gives, and the 1M/100k time ratio. On a busy machine the CPU figure is the honest one:
gc2cl is single-threaded, so on an idle machine wall time ~= CPU time + file I/O.

  bench/run_bench.py --gc2cl build/engine/gc2cl [--sizes 10000,100000,1000000] [--runs 5]
                     [--work /tmp/gc2cl-bench] [--ruleset DIR] [--markdown]
                     [--translate-arg=--no-check]   (gc2cl verifies by default: builds every .cl)
"""
import argparse
import os
import resource
import shutil
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def count_lines(folder):
    total = 0
    for dirpath, _, files in os.walk(folder):
        for f in files:
            with open(os.path.join(dirpath, f), "rb") as fh:
                total += fh.read().count(b"\n")
    return total


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--gc2cl", required=True)
    ap.add_argument("--sizes", default="10000,100000,1000000")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--work", default="/tmp/gc2cl-bench")
    ap.add_argument("--ruleset", default="")
    ap.add_argument("--lines-per-file", type=int, default=5000)
    ap.add_argument("--markdown", action="store_true", help="print a Markdown table too")
    ap.add_argument("--translate-arg", action="append", default=[],
                    help="extra argument for translate (repeatable), e.g. --translate-arg=--no-check")
    args = ap.parse_args()
    gc2cl = os.path.abspath(args.gc2cl)
    os.makedirs(args.work, exist_ok=True)
    rows = []
    for size in [int(s) for s in args.sizes.split(",")]:
        export = os.path.join(args.work, f"export_{size}_{args.lines_per_file}")
        if not os.path.isdir(export):
            subprocess.run([sys.executable, os.path.join(HERE, "gen_export.py"), "--lines", str(size),
                            "--out", export, "--lines-per-file", str(args.lines_per_file)],
                           check=True, stdout=subprocess.DEVNULL)
        lines = count_lines(export)
        walls, cpus = [], []
        for run in range(args.runs):
            out = os.path.join(args.work, f"out_{size}_{run}")
            shutil.rmtree(out, ignore_errors=True)
            cmd = [gc2cl, "translate", export, "-o", out]
            if args.ruleset:
                cmd += ["--ruleset", args.ruleset]
            cmd += args.translate_arg
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            t0 = time.perf_counter()
            with open(os.path.join(args.work, "diagnostics.txt"), "wb") as err:
                rc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=err).returncode
            wall = time.perf_counter() - t0
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            if rc not in (0, 3):
                sys.exit(f"gc2cl failed (exit {rc}) on {export}; see {args.work}/diagnostics.txt")
            walls.append(wall)
            cpus.append((after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime))
            shutil.rmtree(out, ignore_errors=True)
        w, c = statistics.median(walls), statistics.median(cpus)
        rows.append((size, lines, w, c))
        print(f"{lines:>9} lines: median wall {w:7.3f} s ({lines / w:>10,.0f} lines/s), "
              f"median CPU {c:7.3f} s ({lines / c:>10,.0f} lines/s)  [{args.runs} runs]", flush=True)
    by_size = {r[0]: r for r in rows}
    if 100000 in by_size and 1000000 in by_size:
        a, b = by_size[100000], by_size[1000000]
        print(f"1M / 100k: wall x{b[2] / a[2]:.2f}, CPU x{b[3] / a[3]:.2f} (target <= 11)")
    if args.markdown:
        print("\n| lines | median wall (s) | lines/s (wall) | median CPU (s) | lines/s (CPU) |")
        print("|---:|---:|---:|---:|---:|")
        for size, lines, w, c in rows:
            print(f"| {lines:,} | {w:.3f} | {lines / w:,.0f} | {c:.3f} | {lines / c:,.0f} |")


if __name__ == "__main__":
    main()
