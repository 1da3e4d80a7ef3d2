#!/usr/bin/env python3
"""Frames files at scale: time and peak memory of `quatframe frames FILE` (load + print the tree).

Writes three kinds of frames file at several sizes — a parent chain n deep, n siblings under one
root, and one moving frame with n samples in shuffled order — and runs the tool on each under
/usr/bin/time -v, REPEAT times, reporting the median wall time and the largest peak RSS. Linear
means: ten times the input, about ten times the time and the memory above the process's base.

    benchmarks/frames_scale.py build/tools/quatframe/quatframe            # 10k, 100k; samples to 1M
    benchmarks/frames_scale.py QUATFRAME --sizes 1000,10000 --repeat 5

Prints a Markdown table (docs/performance.md, "Frames files at scale").
"""
import argparse
import os
import random
import re
import statistics
import subprocess
import sys
import tempfile


def chain(n):
    parts = ["[frames.f0]\n"]
    for i in range(1, n):
        parts.append(f'[frames.f{i}]\nparent = "f{i - 1}"\naxis = [0, 0, 1]\nangle_deg = 0.001\n')
    return "".join(parts)


def siblings(n):
    parts = ["[frames.root]\n"]
    for i in range(n):
        parts.append(f'[frames.s{i}]\nparent = "root"\norigin_in_parent = [{i}, 0, 0]\n')
    return "".join(parts)


def samples(n):
    # Short samples (a time and an origin on one line), so that a million fit the 64 MiB limit.
    times = list(range(n))
    random.Random(26).shuffle(times)
    parts = ['[frames.world]\n[frames.r]\nparent = "world"\nsamples = [\n']
    for t in times:
        parts.append(f"{{time = {t}, origin_in_parent = [{t}, 0, 0]}},\n")
    parts.append("]\n")
    return "".join(parts)


def run(tool, path, repeat):
    """The median wall time (s), median CPU time (user + system, s) and the largest peak RSS (MiB)
    of `tool frames path` > /dev/null. On a shared machine the CPU time is the steadier figure."""
    walls, cpus, rss = [], [], []
    for _ in range(repeat):
        r = subprocess.run(["/usr/bin/time", "-v", tool, "frames", path], stdout=subprocess.DEVNULL,
                           stderr=subprocess.PIPE, text=True, check=False)
        if r.returncode != 0:
            sys.exit(f"{tool} frames {path} failed:\n{r.stderr}")
        wall = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (?:(\d+):)?(\d+):([\d.]+)", r.stderr)
        h, m, s = wall.groups()
        walls.append(int(h or 0) * 3600 + int(m) * 60 + float(s))
        cpus.append(sum(float(re.search(rf"{k} time \(seconds\): ([\d.]+)", r.stderr).group(1)) for k in ("User", "System")))
        rss.append(int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", r.stderr).group(1)) / 1024)
    return statistics.median(walls), statistics.median(cpus), max(rss)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("tool", help="the quatframe binary")
    ap.add_argument("--sizes", default="10000,100000", help="sizes for the chain and the siblings")
    ap.add_argument("--sample-sizes", default="10000,100000,1000000", help="sizes for the samples")
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    cases = [("chain", chain, int(n)) for n in args.sizes.split(",")]
    cases += [("siblings", siblings, int(n)) for n in args.sizes.split(",")]
    cases += [("shuffled samples", samples, int(n)) for n in args.sample_sizes.split(",")]
    print(f"| file | n | size (MiB) | median wall (s) of {args.repeat} | median CPU (s) | peak RSS (MiB) | RSS per item (bytes) |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    with tempfile.TemporaryDirectory() as tmp:
        for kind, make, n in cases:
            path = os.path.join(tmp, f"{kind.replace(' ', '_')}_{n}.toml")
            with open(path, "w") as f:
                f.write(make(n))
            size = os.path.getsize(path) / 2**20
            wall, cpu, rss = run(args.tool, path, args.repeat)
            print(f"| {kind} | {n} | {size:.1f} | {wall:.2f} | {cpu:.2f} | {rss:.0f} | {rss * 2**20 / n:.0f} |", flush=True)
            os.remove(path)


if __name__ == "__main__":
    main()
