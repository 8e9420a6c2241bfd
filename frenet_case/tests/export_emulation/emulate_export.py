#!/usr/bin/env python3
"""Rewrites a GPU Coder export's .cu files into plain C++ that runs the kernels sequentially on the
CPU (cuda_emulation.h), so the export's arithmetic can be checked against the baseline without a
GPU or gc2cl. Test tooling only: it handles the subset the Frenet export uses.

usage: emulate_export.py EXPORT_DIR OUT_DIR
"""
import pathlib
import re
import sys

LAUNCH = re.compile(r"(\w+)\s*<<<(.*?)>>>\s*\((.*?)\)\s*;", re.S)


def split_config(cfg):
    depth = 0
    for i, ch in enumerate(cfg):
        if ch == "(":
            depth += 1
        elif ch == ")":
            depth -= 1
        elif ch == "," and depth == 0:
            return cfg[:i].strip(), cfg[i + 1:].strip()
    raise ValueError("launch configuration without two arguments: " + cfg)


def rewrite(text):
    def launch(m):
        grid, block = split_config(m.group(2))
        return "emu_launch(%s, %s, [&] { %s(%s); });" % (grid, block, m.group(1), m.group(3))

    return '#include "cuda_emulation.h"\n' + LAUNCH.sub(launch, text)


def main():
    src, out = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    out.mkdir(parents=True, exist_ok=True)
    for cu in sorted(src.glob("*.cu")):
        target = out / (cu.stem + ".cpp")
        text = rewrite(cu.read_text())
        target.write_text(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
