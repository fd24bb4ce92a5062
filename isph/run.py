"""The time loop: build a scene, step it to t_end, sample diagnostics, write the NetCDF file."""

import json
import math
import time

import numpy as np

from isph.build import build
from isph.output import Writer
from isph.stepper import Unstable
from isph.surface import crest, surface_height


def _speed_max(state):
    P, nf = state.particles, state.n_fluid
    return float(np.sqrt(np.max(P.u[:nf] ** 2 + P.v[:nf] ** 2)))


def time_step(scene, u_max):
    """Fixed Δt, or the adaptive (21) Δt = C dr / u_max, at most dt_max."""
    n = scene.numerics
    if n.dt:
        return n.dt
    return min(n.courant * n.dr / u_max, n.dt_max) if u_max > 0 else n.dt_max


def _step_towards(remaining, dt):
    """Δt that lands on the next output time in equal steps no longer than dt: a sliver of a
    step would make the density source (ρ0 − ρ*)/(ρ* Δt²) of (11) explode."""
    return remaining / max(1, math.ceil(remaining / dt - 1e-9))


def _sample(writer, state):
    sc, P, nf = state.scene, state.particles, state.n_fluid
    x, y = P.x[:nf], P.y[:nf]
    dr, level = sc.numerics.dr, sc.water.level
    height, position = (crest(x, y, dr, state.h, state.kernel, level) if sc.output.crest
                        else (np.nan, np.nan))
    gauges = surface_height(x, y, sc.output.gauges, dr, state.h, state.kernel) - level
    volume = float(np.sum(P.m[:nf] / P.rho[:nf]))
    writer.sample(gauges, sample_time=state.t, crest_height=height, crest_x=position,
                  fluid_volume=volume, max_speed=_speed_max(state))


def _surface_flags(state):
    return state.surface if state.surface is not None else np.zeros(state.particles.n, bool)


def simulate(scene, path, progress=None):
    """Run ``scene`` and write ``path``; returns the summary attributes written at the end.

    ``progress(t, dt, steps_per_second)`` is called after each step when given. A run that goes
    unstable is closed with status "failed" and the reason, then `Unstable` is raised again.
    """
    state, stepper = build(scene)
    n = scene.numerics
    writer = Writer(path, scene, state.particles, scene.output.gauges)
    outputs = list(scene.output.times)
    courant_max, violations = 0.0, 0
    t_start = time.perf_counter()
    try:
        writer.fields(0.0, state.particles, _surface_flags(state))
        _sample(writer, state)
        next_sample = scene.output.interval
        while state.t < n.t_end * (1 - 1e-12):
            dt = _step_towards(min([n.t_end] + outputs[:1]) - state.t, time_step(scene, _speed_max(state)))
            stepper.step(dt)
            courant = dt * _speed_max(state) / n.dr
            courant_max = max(courant_max, courant)
            violations += courant > n.courant
            wall = time.perf_counter() - t_start
            writer.step(step_time=state.t, dt=dt, courant=courant, ppe_iterations=state.ppe.iterations,
                        ppe_residual=state.ppe.residual, wall_time=wall,
                        wall_contacts=state.work["wall_contacts"])
            if state.t >= next_sample * (1 - 1e-9):
                _sample(writer, state)
                next_sample += scene.output.interval
            if outputs and state.t >= outputs[0] * (1 - 1e-12):
                writer.fields(state.t, state.particles, _surface_flags(state))
                outputs.pop(0)
            if progress:
                progress(state.t, dt, state.step / max(wall, 1e-9))
    except Unstable as err:
        writer.close("failed", failure=str(err), **_summary(state, stepper, t_start, courant_max, violations))
        raise
    summary = _summary(state, stepper, t_start, courant_max, violations)
    writer.close("complete", **summary)
    return summary


def _summary(state, stepper, t_start, courant_max, violations):
    wall = time.perf_counter() - t_start
    return {"steps": state.step, "wall_seconds": wall, "particle_steps": state.step * state.particles.n,
            "particle_steps_per_second": state.step * state.particles.n / max(wall, 1e-9),
            "courant_max": courant_max, "courant_violations": int(violations),
            "stage_seconds": json.dumps({k: round(v, 4) for k, v in stepper.seconds.items()}),
            "t_reached": state.t}
