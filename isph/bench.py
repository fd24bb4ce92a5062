"""Benchmark: particle-steps per second and the time per step of each stage, for any scene and
over particle spacings, with the pressure solve split into its assembly, the multigrid
hierarchy's builds and the solve itself, the JIT compile time apart, and the peak memory.
Prints figures; asserts nothing."""

import dataclasses
import json
import resource
import time

import numpy as np

from isph.build import build
from isph.run import speed_max, time_step
from isph.scene import load_scene


def peak_memory_mb():
    """The process's peak resident memory so far (MB; Linux reports ru_maxrss in kB)."""
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def measure(scene, steps=None):
    """Seconds per step of each stage over ``steps`` steps (default: the whole run to t_end), with
    the run's own time step (fixed, or the adaptive (21)), after two untimed steps, which compile
    or load the JIT cache (the second step is the first to re-evaluate a neighbour list). The whole
    run is the default because the pressure solve gets harder as the flow develops."""
    t0 = time.perf_counter()
    state, stepper = build(scene)
    for _ in range(2):
        stepper.step(time_step(scene, speed_max(state)))
    first = time.perf_counter() - t0
    stepper.seconds = dict.fromkeys(stepper.seconds, 0.0)
    solver = state.pressure.amg
    builds_before = solver.builds if solver else 0
    ppe = {"assemble": 0.0, "setup": 0.0, "solve": 0.0}
    iterations = []
    t0 = time.perf_counter()
    while (len(iterations) < steps) if steps else state.t < scene.numerics.t_end * (1 - 1e-12):
        stepper.step(time_step(scene, speed_max(state)))
        report = state.pressure.report
        iterations.append(report.iterations)
        for part in ppe:
            ppe[part] += getattr(report, f"{part}_seconds")
    wall = time.perf_counter() - t0
    n, done = state.particles.n, len(iterations)
    return {"scene": scene.name, "dr": scene.numerics.dr, "solver": scene.numerics.solver, "particles": n,
            "steps": done, "simulated_seconds": state.t, "first_step_seconds": first,
            "seconds_per_step": wall / done, "wall_seconds": wall, "particle_steps_per_second": n * done / wall,
            "ppe_iterations_mean": float(np.mean(iterations)),
            "hierarchy_builds": (solver.builds - builds_before) if solver else 0,
            "ppe_seconds_per_step": {k: v / done for k, v in ppe.items()},
            "stage_seconds_per_step": {k: v / done for k, v in stepper.seconds.items()},
            "peak_memory_mb": peak_memory_mb()}


def _report(row):
    stages = ", ".join(f"{k} {1e3 * v:.2f}" for k, v in row["stage_seconds_per_step"].items())
    ppe = ", ".join(f"{k} {1e3 * v:.2f}" for k, v in row["ppe_seconds_per_step"].items())
    print(f"{row['scene']} dr={row['dr']:<7g} solver={row['solver']:<6} N={row['particles']:<6} {row['steps']} steps "
          f"to t = {row['simulated_seconds']:.3g} s in {row['wall_seconds']:.1f} s: "
          f"{1e3 * row['seconds_per_step']:7.2f} ms/step  {row['particle_steps_per_second']:.3g} particle-steps/s  "
          f"PPE its {row['ppe_iterations_mean']:.1f}  first two steps (JIT) {row['first_step_seconds']:.1f} s  "
          f"peak memory {row['peak_memory_mb']:.0f} MB\n"
          f"    ms/step: {stages}\n    pressure solve, ms/step: {ppe} ({row['hierarchy_builds']} hierarchy builds)",
          flush=True)


def main(args):
    rows = []
    for solver in args.solver:
        for dr in args.dr or [None]:
            sets = [*args.set, f"numerics.solver='{solver}'"] + ([f"numerics.dr={dr}"] if dr else [])
            scene = load_scene(args.scene, sets)
            row = measure(scene, args.steps)
            rows.append(row)
            _report(row)
            if scene.porous:
                bare = measure(dataclasses.replace(scene, porous=[]), args.steps)
                row["without_porous_seconds_per_step"] = bare["seconds_per_step"]
                print(f"    same particles without the porous physics: {1e3 * bare['seconds_per_step']:.2f} "
                      f"ms/step; the porous physics costs {100 * (row['seconds_per_step'] / bare['seconds_per_step'] - 1):+.1f} %")
        if len({r["particles"] for r in rows if r["solver"] == solver}) > 1:
            sel = [r for r in rows if r["solver"] == solver]
            slope = np.polyfit(np.log([r["particles"] for r in sel]), np.log([r["seconds_per_step"] for r in sel]), 1)[0]
            print(f"solver={solver}: time per step grows as N^{slope:.2f}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=1)
    return 0
