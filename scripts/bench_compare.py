#!/usr/bin/env python3
"""Compares the benchmarks of two build trees in one run (e.g. this commit against a baseline commit).

Usage: scripts/bench_compare.py BASE_BUILD NEW_BUILD [--rounds 3] [--filter NAME] [--out FILE.md]

Each bench_* program that exists in both trees runs ROUNDS times, alternating base/new so that a busy
or throttling machine hits both alike, pinned to core 0 (taskset). Per benchmark it reports the median
real time of each side, new/base, and the spread of the rounds (max/min of one side): a change is
only worth reading when the ratio is outside that spread. bench_render needs a display (DISPLAY set).
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile


def run_once(exe, out_json):
    cmd = ["taskset", "-c", "0", exe, f"--benchmark_out={out_json}", "--benchmark_out_format=json",
           "--benchmark_repetitions=1"]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(out_json) as f:
        data = json.load(f)
    # Real time per benchmark, in the unit the benchmark states (same on both sides).
    return {b["name"]: (b["real_time"], b.get("time_unit", "ns")) for b in data["benchmarks"]
            if b.get("run_type", "iteration") == "iteration"}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("base")
    ap.add_argument("new")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--filter", default="")
    ap.add_argument("--out", default="")
    args = ap.parse_args()

    names = sorted(n for n in os.listdir(os.path.join(args.new, "bench"))
                   if n.startswith("bench_") and os.access(os.path.join(args.base, "bench", n), os.X_OK)
                   and args.filter in n)
    if not names:
        sys.exit("bench_compare: no bench_* program in both trees")
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for name in names:
            times = {"base": {}, "new": {}}
            try:
                for r in range(args.rounds):
                    for side, tree in (("base", args.base), ("new", args.new)):
                        got = run_once(os.path.join(tree, "bench", name), os.path.join(tmp, f"{side}.json"))
                        for bench, (t, unit) in got.items():
                            times[side].setdefault(bench, []).append((t, unit))
            except subprocess.CalledProcessError as e:
                print(f"bench_compare: {name} failed ({e}); skipped", file=sys.stderr)
                continue
            for bench in sorted(set(times["base"]) & set(times["new"])):
                b = [t for t, _ in times["base"][bench]]
                n = [t for t, _ in times["new"][bench]]
                unit = times["new"][bench][0][1]
                spread = max(max(b) / min(b), max(n) / min(n))
                ratio = statistics.median(n) / statistics.median(b)
                rows.append((name, bench, statistics.median(b), statistics.median(n), unit, ratio, spread))
                print(f"{bench:70s} base {statistics.median(b):12.4g} new {statistics.median(n):12.4g} {unit}"
                      f"  new/base {ratio:5.2f}  spread {spread:4.2f}", flush=True)

    lines = ["| program | benchmark | base (median) | new (median) | new/base | round spread |",
             "|---|---|---|---|---|---|"]
    for name, bench, b, n, unit, ratio, spread in rows:
        flag = " **slower**" if ratio > spread and ratio > 1.0 else ""
        lines.append(f"| {name} | `{bench}` | {b:.4g} {unit} | {n:.4g} {unit} | {ratio:.2f}{flag} | {spread:.2f} |")
    text = "\n".join(lines) + "\n"
    if args.out:
        with open(args.out, "w") as f:
            f.write(text)
    else:
        print(text)


if __name__ == "__main__":
    main()
