#!/usr/bin/env python3
"""Frenet benchmark, two builds (or two settings) side by side (a benchmark, not a test).

Runs `frenet_bench --json` of each SIDE in turn, ROUNDS times, the order alternating round by
round so that the machine's load drifts over both alike, and prints per (side, variant,
candidates, clusters) the median over rounds of each run's median cycle, host overhead and kernel
time, with the translated/sequential speed-up, translated/hand-written host-overhead ratio and
2-cluster/1-cluster speed-up computed within each side. A SIDE is NAME=FRENET_BENCH[,VAR=VALUE...]
(environment settings for that side). Extra frenet_bench options go after --.

  bench/frenet_ab.py --rounds 5 --side before=OLD/frenet_bench --side after=NEW/frenet_bench \\
      [--json F] -- --candidates 4000,50000 --clusters 1,2 --cycles 45
"""
import argparse
import json
import os
import statistics
import subprocess


def parse_side(text):
    name, rest = text.split("=", 1)
    parts = rest.split(",")
    env = dict(p.split("=", 1) for p in parts[1:])
    return name, parts[0], env


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--side", action="append", required=True)
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--json")
    ap.add_argument("extra", nargs="*")
    a = ap.parse_args()
    sides = [parse_side(s) for s in a.side]
    load_start = open("/proc/loadavg").read().split()[:3]
    rows = []  # every result line, tagged with side and round
    for r in range(a.rounds):
        order = sides if r % 2 == 0 else list(reversed(sides))
        for name, exe, env in order:
            out = subprocess.run([exe, "--variants", "baseline,translated,handwritten", "--repeat", "1", "--json"]
                                 + a.extra, env=dict(os.environ, **env), capture_output=True, text=True).stdout
            for line in out.splitlines():
                if line.startswith("{"):
                    rows.append(dict(json.loads(line), side=name, round=r))
    load_end = open("/proc/loadavg").read().split()[:3]
    groups = {}
    for row in rows:
        groups.setdefault((row["side"], row["variant"], row["candidates"], row["clusters"]), []).append(row)

    def med(side, variant, n, c, field):
        g = groups.get((side, variant, n, c), [])
        vals = [x[field] for x in g if field in x]
        return statistics.median(vals) if vals else None

    print("# load at start %s, at end %s; %d rounds" % (" ".join(load_start), " ".join(load_end), a.rounds))
    summary = []
    for (side, variant, n, c) in sorted(groups, key=lambda k: (k[2], k[3], k[1], k[0])):
        line = {"side": side, "variant": variant, "candidates": n, "clusters": c,
                "median_ms": med(side, variant, n, c, "median_ms"),
                "host_overhead_ms": med(side, variant, n, c, "host_overhead_ms"),
                "kernel_ms": med(side, variant, n, c, "kernel_ms")}
        base = med(side, "baseline", n, c, "median_ms")
        if variant != "baseline" and base:
            line["speedup_vs_baseline"] = round(base / line["median_ms"], 3)
        hand = med(side, "handwritten", n, c, "host_overhead_ms")
        if variant == "translated" and hand:
            line["host_over_handwritten"] = round(line["host_overhead_ms"] / hand, 3)
        one = med(side, variant, n, 1, "median_ms")
        if c != 1 and one and variant != "baseline":
            line["speedup_vs_1_cluster"] = round(one / line["median_ms"], 3)
        summary.append(line)
        print("%-7s %-12s N=%-6d clusters=%d median %7.3f ms" % (side, variant, n, c, line["median_ms"])
              + ("  host %.3f kernel %.3f" % (line["host_overhead_ms"], line["kernel_ms"])
                 if line["host_overhead_ms"] is not None else "")
              + "".join("  %s %.2f" % (k, line[k]) for k in
                        ("speedup_vs_baseline", "host_over_handwritten", "speedup_vs_1_cluster") if k in line))
    if a.json:  # one summary line or run per line
        meta = {"rounds": a.rounds, "options": a.extra, "sides": a.side, "load_start": load_start,
                "load_end": load_end}
        with open(a.json, "w") as f:
            f.write('{"meta": %s,\n "summary": [\n' % json.dumps(meta))
            f.write(",\n".join("  " + json.dumps(x) for x in summary))
            f.write('\n ],\n "runs": [\n')
            f.write(",\n".join("  " + json.dumps(x) for x in rows))
            f.write("\n ]}\n")


if __name__ == "__main__":
    main()
