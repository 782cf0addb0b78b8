"""The Python package's overhead, as ratios to C++ measured in the same process and run.

    PYTHONPATH=build/python python3 tests/bench/bench_python.py [--repeats N]

- vtolsim.run(scene) (the run, its Result and summary dict) against the same scene flown by
  sim::RunScene alone in C++ (_vtolsim._time_native_runs), interleaved so that the machine's
  drift falls on both alike; then the log as numpy arrays, made when first asked for.
- A step-wise loop from Python (Simulation.step() and its state dict), in µs per step,
  against the C++ run's µs per step.
Timings, never a test: this prints, it does not pass or fail.
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import vtolsim
from vtolsim import _vtolsim

SCENE = Path(__file__).resolve().parents[2] / "scenes" / "run11-high50.toml"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=30, help="pairs of timed runs (default 30)")
    args = parser.parse_args()
    scene = vtolsim.load_scene(SCENE)
    steps = vtolsim.run(scene).steps
    native, python, log = [], [], []
    for _ in range(args.repeats):
        native.append(_vtolsim._time_native_runs(scene, 1))
        start = time.perf_counter()
        result = vtolsim.run(scene)
        result.summary
        python.append(time.perf_counter() - start)
        start = time.perf_counter()
        result.log
        log.append(time.perf_counter() - start)
    c, p, l = (statistics.median(v) for v in (native, python, log))
    print(f"{SCENE.name}: {steps} steps, medians of {args.repeats} interleaved runs")
    print(f"  C++ RunScene            {c * 1e3:8.2f} ms  ({c / steps * 1e6:.2f} us/step)")
    print(f"  vtolsim.run + summary   {p * 1e3:8.2f} ms  overhead {100 * (p / c - 1):+.1f} %")
    print(f"  result.log (numpy)      {l * 1e3:8.2f} ms  ({100 * l / c:.1f} % of the run, once)")
    sim = vtolsim.Simulation(scene)
    start = time.perf_counter()
    for _ in range(steps):
        sim.step()
    bare = time.perf_counter() - start
    sim = vtolsim.Simulation(scene)
    start = time.perf_counter()
    for _ in range(steps):
        state = sim.state
        sim.step(state["vxc_mps"], state["vzc_mps"])
    with_state = time.perf_counter() - start
    print(f"  Simulation.step()       {bare / steps * 1e6:8.2f} us/step  ({bare / c:.2f} x the C++ run)")
    print(f"  state + step(vxc, vzc)  {with_state / steps * 1e6:8.2f} us/step  ({with_state / c:.2f} x)")


if __name__ == "__main__":
    main()
