#!/usr/bin/env python3
"""f2 through Python on 10⁵ frames against the C++ f2 benchmark (bench/bench_f2.cpp), in the
same run: frames/s of ``mmmsim.f2(motion)`` (one call; the C++ loop over the frames, GIL
released) vs ``BM_F2_MmmToArmar_SmoothMotion`` (f2.convert frame by frame, one core). Both in
CPU time (Google Benchmark's default), so that other load on the machine does not skew the ratio;
the Python wall-clock rate is printed too.

Usage: PYTHONPATH=build/python python3 python/bench/bench_f2.py [build/bench/bench_f2] [--repeat N]
Prints both throughputs and their ratio (goal: Python ≥ 80 % of C++).
"""
import argparse
import json
import pathlib
import subprocess
import time
from typing import Tuple

import numpy as np

import mmmsim

FRAMES = 100_000
first_call = (0.0, 0.0)  # frames/s (CPU, wall) of the first large call, set by python_rate


def smooth_mmm(frames: int) -> "mmmsim.Motion":
    """A smooth whole-body motion at 100 Hz, as bench_f2.cpp's: every value a slow sinusoid
    (±0.8 rad; ±1 m for the root translation)."""
    rng = np.random.default_rng(4)
    phase, freq = 6.3 * rng.random(52), 0.2 + 1.5 * rng.random(52)
    f = np.arange(frames)[:, None]
    amplitude = np.where(np.arange(52) < 3, 1000.0, 0.8)
    q = amplitude * np.sin(freq * 0.01 * f + phase)
    return mmmsim.Motion(q, t_ms=10.0 * np.arange(frames), layout="mmm")


def python_rate(motion: "mmmsim.Motion", repeat: int) -> Tuple[float, float]:
    """(frames per CPU second, frames per wall second), each the best of `repeat` calls. CPU time
    of this thread (f2 runs in it, the GIL released) is what Google Benchmark rates by default,
    so the CPU figure is the like-for-like one on a shared machine."""
    mmmsim.f2(smooth_mmm(10))  # builds and caches the correspondence
    c0, w0 = time.thread_time(), time.perf_counter()
    mmmsim.f2(motion)  # the first large call: its output pages are new to the process
    global first_call
    first_call = (len(motion) / (time.thread_time() - c0), len(motion) / (time.perf_counter() - w0))
    best_cpu = best_wall = float("inf")
    for _ in range(repeat):
        c0, w0 = time.thread_time(), time.perf_counter()
        out = mmmsim.f2(motion)
        best_cpu = min(best_cpu, time.thread_time() - c0)
        best_wall = min(best_wall, time.perf_counter() - w0)
        assert out.q.shape == (len(motion), 27)
    return len(motion) / best_cpu, len(motion) / best_wall


def cpp_rate(binary: pathlib.Path) -> float:
    r = subprocess.run([str(binary), "--benchmark_filter=BM_F2_MmmToArmar_SmoothMotion$", "--benchmark_format=json",
                        "--benchmark_min_time=1"], capture_output=True, text=True, check=True)
    return json.loads(r.stdout)["benchmarks"][0]["items_per_second"]


def main() -> None:
    root = pathlib.Path(__file__).resolve().parents[2]
    ap = argparse.ArgumentParser()
    ap.add_argument("bench_f2", nargs="?", default=str(root / "build" / "bench" / "bench_f2"))
    ap.add_argument("--repeat", type=int, default=10)
    a = ap.parse_args()
    motion = smooth_mmm(FRAMES)
    cpp = cpp_rate(pathlib.Path(a.bench_f2))
    py, py_wall = python_rate(motion, a.repeat)
    cpp_after = cpp_rate(pathlib.Path(a.bench_f2))  # the machine is shared: bracket the Python run
    cpp_mean = 0.5 * (cpp + cpp_after)
    print(f"C++  bench_f2 BM_F2_MmmToArmar_SmoothMotion: {cpp / 1e6:.3f} / {cpp_after / 1e6:.3f} M frames/s (before / after)")
    print(f"Python mmmsim.f2 on {FRAMES} frames (best of {a.repeat}): {py / 1e6:.3f} M frames per CPU second, "
          f"{py_wall / 1e6:.3f} M frames per wall second")
    print(f"  first call (fresh output memory, page faults included): {first_call[0] / 1e6:.3f} M frames per CPU second, "
          f"{first_call[1] / 1e6:.3f} M frames per wall second")
    print(f"ratio Python / C++ (CPU time, as Google Benchmark rates): {100 * py / cpp_mean:.1f} %  (goal ≥ 80 %)")


if __name__ == "__main__":
    main()
