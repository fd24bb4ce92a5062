"""Benchmark: particle-steps per second and the time per step of each stage, over particle
spacings, with the JIT compile time reported apart. Prints figures; asserts nothing."""

import dataclasses
import json
import time

import numpy as np

from isph.build import build
from isph.scene import load_scene


def measure(scene, steps=None):
    """Seconds per step of each stage over ``steps`` steps (default: the whole run to t_end), after
    two untimed steps, which compile or load the JIT cache (the second step is the first to
    re-evaluate a neighbour list). The whole run is the default because the pressure solve gets
    harder as the wave develops."""
    dt = scene.numerics.dt or scene.numerics.dt_max
    steps = steps or max(1, round(scene.numerics.t_end / dt) - 2)
    t0 = time.perf_counter()
    state, stepper = build(scene)
    for _ in range(2):
        stepper.step(dt)
    first = time.perf_counter() - t0
    stepper.seconds = dict.fromkeys(stepper.seconds, 0.0)
    iterations = []
    t0 = time.perf_counter()
    for _ in range(steps):
        stepper.step(dt)
        iterations.append(state.pressure.report.iterations)
    wall = time.perf_counter() - t0
    n = state.particles.n
    return {"dr": scene.numerics.dr, "solver": scene.numerics.solver, "particles": n, "steps": steps,
            "first_step_seconds": first, "seconds_per_step": wall / steps,
            "particle_steps_per_second": n * steps / wall, "ppe_iterations_mean": float(np.mean(iterations)),
            "stage_seconds_per_step": {k: v / steps for k, v in stepper.seconds.items()}}


def main(args):
    rows = []
    for solver in args.solver:
        for dr in args.dr:
            scene = load_scene(args.scene, [*args.set, f"numerics.dr={dr}", f"numerics.solver='{solver}'"])
            row = measure(scene, args.steps)
            rows.append(row)
            if scene.porous:
                bare = measure(dataclasses.replace(scene, porous=[]), args.steps)
                row["without_porous_seconds_per_step"] = bare["seconds_per_step"]
                print(f"    same particles without the porous physics: {1e3 * bare['seconds_per_step']:.2f} "
                      f"ms/step; the porous physics costs {100 * (row['seconds_per_step'] / bare['seconds_per_step'] - 1):+.1f} %")
            stages = ", ".join(f"{k} {1e3 * v:.2f}" for k, v in row["stage_seconds_per_step"].items())
            print(f"dr={dr:<7g} solver={solver:<6} N={row['particles']:<6} {row['steps']} steps "
                  f"{1e3 * row['seconds_per_step']:7.2f} ms/step  {row['particle_steps_per_second']:.3g} "
                  f"particle-steps/s  PPE its {row['ppe_iterations_mean']:.0f}  first two steps (JIT) "
                  f"{row['first_step_seconds']:.1f} s\n    ms/step: {stages}", flush=True)
        if len({r["particles"] for r in rows if r["solver"] == solver}) > 1:
            sel = [r for r in rows if r["solver"] == solver]
            slope = np.polyfit(np.log([r["particles"] for r in sel]), np.log([r["seconds_per_step"] for r in sel]), 1)[0]
            print(f"solver={solver}: time per step grows as N^{slope:.2f}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=1)
    return 0
