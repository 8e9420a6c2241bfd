#!/usr/bin/env python3
"""Generates a synthetic GPU-Coder-style export of about N lines, for gc2cl's throughput benchmark.

The mix follows ../shared/design/gpucoder_patterns.md: static __global__ kernels declared twice
(prototype + __launch_bounds__ definition) with wrapped signatures and array parameters,
static_cast, mwGetGlobalThreadIndex and grid-stride loops, raw threadIdx/blockIdx arithmetic,
__shared__ tiles with __syncthreads, math calls, brace-init for headers, MATLAB comments copied
through, host code with pointer-to-array device buffers, cudaMalloc/cudaMemcpy/cudaFree, dirty
flags, literal and variable launch configs wrapped over lines, mwGetLaunchParameters1D.
Deterministic for a given (lines, seed): the output is byte-identical run to run.

  bench/gen_export.py --lines 100000 --out /tmp/export_100k [--lines-per-file 5000] [--seed 1]
"""
import argparse
import os
import random


def kernel(rng, name, idx):
    """Returns (prototype, definition, launch info) for one kernel."""
    n = rng.choice([8, 16, 100, 1000, 4096, 40000])
    n_in = rng.randint(1, 3)
    scalars = [f"const real_T s{j}" for j in range(rng.randint(0, 3))]
    arrays = [f"const real_T x{j}[{n}]" for j in range(n_in)]
    params = scalars + arrays + [f"real_T y[{n}]"]
    bounds = rng.choice([32, 512, 1024, 1024, 512, 128])
    style = rng.choice(["mw", "mw", "stride", "raw", "shared"])

    def wrap(head, items, indent="  "):
        # GPU Coder wraps at 80 columns, breaking anywhere between tokens.
        line, out = head, []
        for k, item in enumerate(items):
            piece = item + (", " if k + 1 < len(items) else ")")
            if len(line) + len(piece) > 80:
                out.append(line.rstrip())
                line = indent + piece
            else:
                line += piece
        out.append(line)
        return "\n".join(out)

    proto = wrap(f"static __global__ void {name}(", params) + ";\n"
    body = []
    names = ["dim3 blockArg", "dim3 gridArg"] + params
    args_comment = "\n".join(f"//                {p}" for p in names[1:])
    body.append(f"//\n// Arguments    : {names[0]}\n{args_comment}\n// Return Type  : void\n//")
    body.append(wrap(f"static __global__ __launch_bounds__({bounds}, 1) void {name}(", params))
    body.append("{")
    s = " + s0" if scalars else ""
    if style == "mw":
        body += [
            "  int32_T i;",
            "  i = static_cast<int32_T>(mwGetGlobalThreadIndex());",
            f"  if (i < {n}) {{",
            "    real_T t;",
            "",
            "    //  Scale and shift the input, as the MATLAB function does.",
            f"    t = x0[i] * 2.0{s};",
            "    t = fabs(t) + floor(t / 3.0);",
            "    if (isnan(t)) {",
            "      t = 0.0;",
            "    }",
            f"    y[i] = static_cast<real_T>(static_cast<int32_T>(t)) + sqrt(fabs(x0[i]));",
            "  }",
        ]
    elif style == "stride":
        body += [
            "  uint64_T gStride;",
            "  uint64_T gThreadId;",
            "  gThreadId = mwGetGlobalThreadIndexInXDimension();",
            "  gStride = mwGetTotalThreadsLaunched();",
            f"  for (uint64_T idx{{gThreadId}}; idx <= {n - 1}ULL; idx += gStride) {{",
            "    int32_T k;",
            "    k = static_cast<int32_T>(idx);",
            "    //  grid-stride loop body (variable-size data)",
            f"    y[k] = exp(x0[k]) * cos(x0[k]){s};",
            "  }",
        ]
    elif style == "raw":
        body += [
            "  uint32_T threadId;",
            "  uint32_T blockId;",
            "  int32_T i;",
            "  threadId = ((threadIdx.x + threadIdx.y * blockDim.x) + threadIdx.z *",
            "              blockDim.x * blockDim.y);",
            "  blockId = ((blockIdx.x + blockIdx.y * gridDim.x) + blockIdx.z * gridDim.x *",
            "             gridDim.y);",
            "  i = static_cast<int32_T>(threadId + blockId * (blockDim.x * blockDim.y *",
            "    blockDim.z));",
            f"  if (i < {n}) {{",
            f"    y[i] = x0[i] * x0[i]{s};",
            "  }",
        ]
    else:
        body += [
            "  __shared__ real_T tile[32];",
            "  int32_T i;",
            "  i = static_cast<int32_T>(mwGetGlobalThreadIndex());",
            f"  tile[threadIdx.x] = (i < {n}) ? x0[i] : 0.0;",
            "  __syncthreads();",
            f"  if (i < {n}) {{",
            "    // neighbour average inside the tile",
            "    y[i] = 0.5 * (tile[threadIdx.x] + tile[(threadIdx.x + 1U) % 32U]);",
            "  }",
        ]
    body.append("}")
    definition = "\n".join(body) + "\n"
    launch = dict(name=name, n=n, bounds=bounds, scalars=len(scalars), n_in=n_in)
    return proto, definition, launch


def host_function(rng, fn, launches):
    lines = [f"//\n// Arguments    : const real_T in[1000]\n//                real_T out[1000]\n// Return Type  : void\n//",
             f"void {fn}(const real_T in[1000], real_T out[1000])", "{"]
    for L in launches:
        lines.append(f"  real_T (*gpu_x_{L['name']})[{L['n']}];")
        lines.append(f"  real_T (*gpu_y_{L['name']})[{L['n']}];")
    lines += ["  dim3 block;", "  dim3 grid;", "  boolean_T validLaunchParams;",
              "  boolean_T y_dirtyOnGpu;", "  y_dirtyOnGpu = false;"]
    for L in launches:
        b = L["n"] * 8
        lines.append(f"  cudaMalloc(&gpu_y_{L['name']}, {b}ULL);")
        lines.append(f"  cudaMalloc(&gpu_x_{L['name']}, {b}ULL);")
    for L in launches:
        k = L["name"]
        b = L["n"] * 8
        lines.append(f"  cudaMemcpy(*gpu_x_{k}, (void *)&in[0], {b}ULL,")
        lines.append("             cudaMemcpyHostToDevice);")
        args = [f"static_cast<real_T>({j}) * 0.5" for j in range(L["scalars"])]
        args += [f"*gpu_x_{k}"] * L["n_in"] + [f"*gpu_y_{k}"]
        if rng.random() < 0.6:
            cfg = f"dim3({max(1, L['n'] // L['bounds'])}U, 1U, 1U), dim3({L['bounds']}U, 1U, 1U)"
            head = f"  {k}<<<{cfg}>>>("
            lines.append(head + args[0] + ("," if len(args) > 1 else ");"))
            if len(args) > 1:
                lines.append("    " + ", ".join(args[1:]) + ");")
        else:
            lines.append(f"  validLaunchParams = mwGetLaunchParameters1D(static_cast<real_T>({L['n']}),")
            lines.append("    &grid, &block, 1024U, 65535U);")
            lines.append("  if (validLaunchParams) {")
            lines.append(f"    {k}<<<grid, block>>>(")
            lines.append("      " + ", ".join(args) + ");")
            lines.append("  }")
        lines.append("  y_dirtyOnGpu = true;")
        lines.append("  if (y_dirtyOnGpu) {")
        lines.append(f"    cudaMemcpy(&out[0], *gpu_y_{k}, {b}ULL, cudaMemcpyDeviceToHost);")
        lines.append("    y_dirtyOnGpu = false;")
        lines.append("  }")
    for L in launches:
        lines.append(f"  cudaFree(*gpu_x_{L['name']});")
        lines.append(f"  cudaFree(*gpu_y_{L['name']});")
    lines.append("}")
    return "\n".join(lines) + "\n"


def translation_unit(rng, stem, target_lines):
    protos, defs, hosts = [], [], []
    lines = 0
    k = 0
    pending = []
    while lines < target_lines:
        name = f"{stem}_kernel{k + 1}"
        p, d, L = kernel(rng, name, k)
        protos.append(p)
        defs.append(d)
        pending.append(L)
        lines += p.count("\n") + d.count("\n") + 1 + 14
        k += 1
        if len(pending) == 4:
            h = host_function(rng, f"{stem}_part{len(hosts) + 1}", pending)
            hosts.append(h)
            lines += h.count("\n") + 1
            pending = []
    if pending:
        hosts.append(host_function(rng, f"{stem}_part{len(hosts) + 1}", pending))
    head = (f"//\n// File: {stem}.cu\n//\n// GPU Coder version                    : 24.1\n"
            f"// CUDA/C/C++ source code generated on  : 01-Jan-2026 00:00:00\n//\n\n"
            f"// Include Files\n#include \"{stem}.h\"\n#include \"rtwtypes.h\"\n"
            f"#include \"MWCudaDimUtility.hpp\"\n#include \"MWLaunchParametersUtilities.hpp\"\n"
            f"#include <cmath>\n\n// Function Declarations\n")
    text = head + "\n".join(protos) + "\n// Function Definitions\n" + "\n".join(defs) + "\n" + "\n".join(hosts)
    text += f"\n//\n// File trailer for {stem}.cu\n//\n// [EOF]\n//\n"
    header = (f"#ifndef {stem.upper()}_H\n#define {stem.upper()}_H\n#include \"rtwtypes.h\"\n"
              + "".join(f"extern void {stem}_part{j + 1}(const real_T in[1000], real_T out[1000]);\n"
                        for j in range(len(hosts)))
              + "#endif\n")
    return text, header


RTWTYPES = """#ifndef RTWTYPES_H
#define RTWTYPES_H
typedef double real_T;
typedef float real32_T;
typedef int int32_T;
typedef unsigned int uint32_T;
typedef unsigned long long uint64_T;
typedef bool boolean_T;
#endif
"""


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--lines", type=int, required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--lines-per-file", type=int, default=5000)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    rng = random.Random(args.seed)
    os.makedirs(args.out, exist_ok=True)
    total = 0
    index = 0
    with open(os.path.join(args.out, "rtwtypes.h"), "w") as f:
        f.write(RTWTYPES)
    total += RTWTYPES.count("\n")
    while total < args.lines:
        index += 1
        stem = f"synth{index:04d}"
        want = min(args.lines_per_file, args.lines - total)
        text, header = translation_unit(rng, stem, max(want - 20, 50))
        with open(os.path.join(args.out, stem + ".cu"), "w") as f:
            f.write(text)
        with open(os.path.join(args.out, stem + ".h"), "w") as f:
            f.write(header)
        total += text.count("\n") + header.count("\n")
    print(f"{args.out}: {index} translation units, {total} lines")


if __name__ == "__main__":
    main()
