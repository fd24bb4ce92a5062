"""The time loop: build a scene, step it to t_end, sample diagnostics, write the NetCDF file, and
checkpoint it so that a killed run can be resumed."""

import json
import math
import sys
import time
from dataclasses import dataclass, field

import numpy as np

from isph import checkpoint
from isph.build import build
from isph.output import Writer
from isph.particles import cell_stretch
from isph.porous import particle_volume
from isph.probes import probe_pressure
from isph.runup import runup, sloping_faces
from isph.health import Unstable, volume_or_fail
from isph.loads import solid_forces, wall_pushes
from isph.scene import SceneError
from isph.surface import crest, surface_height


def speed_max(state):
    """Largest fluid speed (m/s)."""
    P, nf = state.particles, state.n_fluid
    return float(np.sqrt(np.max(P.u[:nf] ** 2 + P.v[:nf] ** 2)))


def time_step(scene, u_max):
    """Fixed Δt, or the adaptive (21) Δt = C dr / u_max, at most dt_max."""
    numerics = scene.numerics
    if numerics.dt:
        return numerics.dt
    return min(numerics.courant * numerics.dr / u_max, numerics.dt_max) if u_max > 0 else numerics.dt_max


def _step_towards(remaining, dt):
    """Δt that lands on the next output time in equal steps no longer than dt: a sliver of a
    step would make the density source (ρ0 − ρ*)/(ρ* Δt²) of (11) explode."""
    return remaining / max(1, math.ceil(remaining / dt - 1e-9))


@dataclass
class Loop:
    """Everything the time loop carries from one step to the next: a checkpoint is this object."""

    scene_json: str
    stepper: object
    outputs: list  # field output times still to come
    next_sample: float
    counts: dict = field(default_factory=dict)  # records in the file (Writer.counts)
    courant_max: float = 0.0
    violations: int = 0
    wall_before: float = 0.0  # wall seconds spent by the processes before this one

    @property
    def state(self):
        return self.stepper.state


def _sample(writer, state):
    sc, P, nf = state.scene, state.particles, state.n_fluid
    x, y = P.x[:nf], P.y[:nf]
    dr, level = sc.numerics.dr, sc.water.level
    stretch = cell_stretch(sc, P.m[:nf])
    volume = particle_volume(sc.porous, x, y, dr, stretch)
    height, position = (crest(x, y, dr, state.h, state.kernel, level, sc.wave_depth, volume) if sc.output.crest
                        else (np.nan, np.nan))
    gauges = surface_height(x, y, sc.output.gauges, dr, state.h, state.kernel, volume) - level
    fluid = float(np.sum(P.m[:nf] / P.rho[:nf]))
    rest = state.rest_density[:nf]  # the water's volume m/ρ0 of a particle is n̄ of its m/ρ (isph.porous)
    particle_water = P.m[:nf] * (rest / sc.water.density) / np.where(state.surface[:nf], rest, P.rho[:nf])
    water = float(np.sum(particle_water))
    beyond = np.array([np.sum(particle_water[x > section]) for section in sc.output.sections])
    rows = state.n_rows  # fluid and wall particles
    probes = probe_pressure(sc.output.probes, P.x[:rows], P.y[:rows], P.p[:rows], P.m[:rows] / P.rho[:rows],
                            np.arange(rows) < nf, state.h, state.kernel)
    writer.sample(solid_forces(state), gauge_elevation=gauges, probe_pressure=probes, volume_beyond=beyond,
                  wall_push=wall_pushes(state), sample_time=state.t, crest_height=height, crest_x=position,
                  fluid_volume=fluid, water_volume=water, max_speed=speed_max(state), front_x=float(x.max()),
                  water_top=float(y.max()),
                  runup=runup(sloping_faces(sc), x, y, dr, level, stretch),
                  paddle_x=state.paddle.x if state.paddle else np.nan)
    volume_or_fail(state, water)


def _start(scene, path):
    state, stepper = build(scene)
    writer = Writer(path, scene, state.particles, scene.output.gauges)
    writer.fields(0.0, state.particles, state.surface)
    _sample(writer, state)
    return Loop(scene.to_json(), stepper, list(scene.output.times), scene.output.interval), writer


def _resume(scene, path):
    """The loop and writer of the killed run at ``path``, or None when it left no checkpoint."""
    loop = checkpoint.load(path)
    if loop is None:
        return None
    if loop.scene_json != scene.to_json():
        raise SceneError(f"--resume: the scene (with its --set values) differs from the one {path} was started with")
    return loop, Writer.reopen(path, loop.counts)


def simulate(scene, path, progress=None, resume=False, checkpoint_every=60.0):
    """Run ``scene`` and write ``path``; returns the summary attributes written at the end.

    ``progress(t, dt, steps_per_second)`` is called after each step when given. The loop is
    checkpointed at the first sample after each ``checkpoint_every`` wall seconds (0: at every
    sample); with ``resume`` the run carries on from the checkpoint of a killed run at ``path``
    and ends with the same data as an unbroken run. A run that goes unstable is closed with
    status "failed" and the reason, then `Unstable` is raised again.
    """
    resumed = _resume(scene, path) if resume else None
    if resume and resumed is None:
        print(f"{path}: no checkpoint to resume from; starting at t = 0", file=sys.stderr)
    loop, writer = resumed or _start(scene, path)
    state, stepper, numerics = loop.state, loop.stepper, scene.numerics
    t_start = time.perf_counter()  # wall time since then is not yet in loop.wall_before
    wall = loop.wall_before
    try:
        while state.t < numerics.t_end * (1 - 1e-12):
            dt = _step_towards(min([numerics.t_end] + loop.outputs[:1]) - state.t, time_step(scene, speed_max(state)))
            stepper.step(dt)
            courant = dt * speed_max(state) / numerics.dr
            loop.courant_max = max(loop.courant_max, courant)
            loop.violations += courant > numerics.courant
            wall = loop.wall_before + time.perf_counter() - t_start
            ppe = state.pressure.report
            writer.step(step_time=state.t, dt=dt, courant=courant, ppe_iterations=ppe.iterations,
                        ppe_residual=ppe.residual, wall_time=wall,
                        wall_contacts=state.walls.held if state.walls else 0)
            if loop.outputs and state.t >= loop.outputs[0] * (1 - 1e-12):
                writer.fields(state.t, state.particles, state.surface)
                loop.outputs.pop(0)
            if state.t >= loop.next_sample * (1 - 1e-9):
                _sample(writer, state)
                loop.next_sample += scene.output.interval
                if time.perf_counter() - t_start >= checkpoint_every:
                    loop.counts, loop.wall_before = writer.counts(), wall
                    checkpoint.save(path, loop)
                    t_start = time.perf_counter()
            if progress:
                progress(state.t, dt, state.step / max(wall, 1e-9))
    except Unstable as err:
        writer.close("failed", failure=str(err), **_summary(loop, wall))
        checkpoint.remove(path)
        raise
    summary = _summary(loop, wall)
    writer.close("complete", **summary)
    checkpoint.remove(path)
    return summary


def _summary(loop, wall):
    state, stepper = loop.state, loop.stepper
    return {"steps": state.step, "wall_seconds": wall, "particle_steps": state.step * state.particles.n,
            "particle_steps_per_second": state.step * state.particles.n / max(wall, 1e-9),
            "courant_max": loop.courant_max, "courant_violations": int(loop.violations),
            "stage_seconds": json.dumps({k: round(v, 4) for k, v in stepper.seconds.items()}),
            "t_reached": state.t}
