"""Turns Google Benchmark JSON (aggregates) into docs/performance.md tables: medians, best peer, ratio."""
import json
import platform
import subprocess
import sys

path, reps = sys.argv[1], sys.argv[2]
data = json.load(open(path))
medians = {}
for b in data["benchmarks"]:
    if b.get("aggregate_name") != "median":
        continue
    medians[b["run_name"]] = b

def ns_per_item(b):
    # real_time is per iteration, in the benchmark's time unit; items per second gives per item.
    return 1e9 / b["items_per_second"]

def cpu_model():
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor()

ops = {}
batches = {}
for name, b in medians.items():
    parts = name.split("/")
    if len(parts) == 3:
        op, lib, scalar = parts
        ops.setdefault((op, scalar), {})[lib] = ns_per_item(b)
    elif len(parts) == 4:
        op, lib, scalar, n = parts
        batches.setdefault((op, scalar, int(n)), {})[lib] = b

ctx = data.get("context", {})
print("# quatframe performance\n")
print(f"Machine: {cpu_model()}, {ctx.get('num_cpus')} CPUs, {ctx.get('mhz_per_cpu')} MHz; "
      f"library build: {ctx.get('library_build_type')}; g++ -O3 -march=native.")
print(f"Command: `benchmarks/run --write` ({reps} repetitions, medians). Date: {ctx.get('date')}.")
print("The machine is shared and noisy: compare ratios within one run, not absolute times across runs.\n")
print("## Single operations (ns per operation, throughput over an L1-resident pool; `_latency`: dependent chain)\n")
print("| operation | scalar | quatframe | best peer | peer | ratio (≤ 1: quatframe faster) |")
print("|---|---|---|---|---|---|")
for (op, scalar) in sorted(ops):
    libs = ops[(op, scalar)]
    if "quatframe" not in libs:
        continue
    peers = {k: v for k, v in libs.items() if k != "quatframe"}
    if peers:
        best = min(peers, key=peers.get)
        print(f"| {op} | {scalar} | {libs['quatframe']:.2f} | {best} | {peers[best]:.2f} | {libs['quatframe'] / peers[best]:.2f} |")
    else:
        print(f"| {op} | {scalar} | {libs['quatframe']:.2f} | — | — | — |")

print("\n## Batches (million vectors per second; % of memcpy bandwidth, same run)\n")
print("GB/s counts every byte read and written once (one rotation: 3 values in, 3 out per vector;")
print("per vector: 4 + 3 in, 3 out). % of copy: that rate against memcpy's of the one-rotation batch's")
print("bytes at the same N, counted the same way. batch_euler_zyx, batch_compose: rotations per second.\n")
print("| batch | scalar | N | quatframe Mvec/s | quatframe GB/s | % of copy | best peer | peer Mvec/s | ratio (≥ 1: quatframe faster) |")
print("|---|---|---|---|---|---|---|---|---|")
for (op, scalar, n) in sorted(batches):
    if op == "copy":
        continue
    libs = batches[(op, scalar, n)]
    if "quatframe" not in libs:
        continue
    q = libs["quatframe"]
    copy = batches.get(("copy", scalar, n), {}).get("memcpy")
    pct = f"{100 * q['bytes_per_second'] / copy['bytes_per_second']:.0f} %" if copy and "bytes_per_second" in q and op in ("batch_one_rotation", "batch_per_vector") else "—"
    gbs = f"{q['bytes_per_second'] / 1e9:.1f}" if "bytes_per_second" in q else "—"
    peers = {k: v for k, v in libs.items() if not k.startswith("quatframe")}
    if peers:
        best = max(peers, key=lambda k: peers[k]["items_per_second"])
        ratio = q["items_per_second"] / peers[best]["items_per_second"]
        print(f"| {op} | {scalar} | {n:g} | {q['items_per_second'] / 1e6:.1f} | {gbs} | {pct} | {best} | {peers[best]['items_per_second'] / 1e6:.1f} | {ratio:.2f} |")
    else:
        print(f"| {op} | {scalar} | {n:g} | {q['items_per_second'] / 1e6:.1f} | {gbs} | {pct} | — | — | — |")
print("\n## Batch kernels, old and new (same run)\n")
print("quatframe-v0: the header-only kernels before the compiled batch component, their SIMD paths chosen by")
print("this binary's `-march=native` (benchmarks/legacy/batch_v0.hpp). quatframe: the compiled component,")
print(f"built without any -m flag, its kernels chosen at run time by the CPU (here: {ctx.get('quatframe_batch_target', '?')}).\n")
print("| batch | scalar | N | new Mvec/s | old Mvec/s | new / old |")
print("|---|---|---|---|---|---|")
for (op, scalar, n) in sorted(batches):
    libs = batches[(op, scalar, n)]
    if "quatframe" in libs and "quatframe-v0" in libs:
        new, old = libs["quatframe"]["items_per_second"], libs["quatframe-v0"]["items_per_second"]
        print(f"| {op} | {scalar} | {n:g} | {new / 1e6:.1f} | {old / 1e6:.1f} | {new / old:.2f} |")
print("\n## Copy bandwidth (memcpy of the one-rotation batch's bytes, read + write)\n")
print("| scalar | N | GB/s |")
print("|---|---|---|")
for (op, scalar, n) in sorted(batches):
    if op == "copy":
        print(f"| {scalar} | {n:g} | {batches[(op, scalar, n)]['memcpy']['bytes_per_second'] / 1e9:.1f} |")
