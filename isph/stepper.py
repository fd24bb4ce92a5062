"""One time step of the two-step projection (Cummins & Rudman 1999; Shao & Lo 2003), as a list of
stages chosen by the scene.

Read top to bottom, a rigid-bed step is:
  neighbours at r_t → predictor (6), (8) → drift (7) → neighbours at r* → density (5) and free
  surface (20) → pressure solve (11) → corrector (10), (12), (13) → health check.
Other physics (porous friction, the interface layers) are further stages put into
the list by the builder; the stages here never test for them.
"""

import time
from dataclasses import dataclass, field

import numpy as np

from isph import operators
from isph.kernels import KERNELS, kernel_value
from isph.neighbours import Grid, PairBuffers, find_pairs, refresh_pairs
from isph.particles import DUMMY, FLUID
from isph.pressure import PressureSolver


class Unstable(RuntimeError):
    """The run cannot go on; the message says when, where and why in one line."""


@dataclass
class State:
    """Particles plus everything a step shares between its stages."""

    particles: object
    scene: object
    h: float
    kernel: int
    grid: Grid
    skin: float  # Verlet skin of the neighbour lists (isph.neighbours)
    t: float = 0.0
    step: int = 0
    dt: float = 0.0
    pairs: object = None
    xs: np.ndarray = None  # predicted positions r*
    ys: np.ndarray = None
    us: np.ndarray = None  # predicted velocities u*
    vs: np.ndarray = None
    surface: np.ndarray = None
    ppe: object = None
    work: dict = field(default_factory=dict)
    buffers: PairBuffers = field(default_factory=PairBuffers)  # memory the searches write into

    @property
    def n_fluid(self):
        return self.work["n_fluid"]

    @property
    def n_rows(self):
        return self.work["n_rows"]


def _pairs_at(s, x, y):
    """Pairs of the fluid and wall particles at (x, y): the list in hand re-evaluated there while
    no particle has moved more than skin/2 since its search (`refresh_pairs`), else a new search."""
    if s.pairs is None or not refresh_pairs(s.pairs, x, y, s.h, s.kernel):
        s.pairs = find_pairs(x, y, s.h, s.kernel, s.grid, s.n_rows, s.buffers, s.skin)


def neighbours_now(s):
    """Pairs at r_t, for the predictor."""
    _pairs_at(s, s.particles.x, s.particles.y)


def predictor(s):
    """(6), (8): u* = u_t + (g + (μ/ρ)∇²u) Δt for the fluid particles."""
    P, nf = s.particles, s.n_fluid
    ax, ay = s.work["ax"], s.work["ay"]
    operators.viscous_acceleration(nf, P.m, P.rho, P.u, P.v, s.scene.water.viscosity, s.pairs.ptr,
                                   s.pairs.nbr, s.pairs.f, ax, ay)
    s.us = P.u.copy()
    s.vs = P.v.copy()
    s.us[:nf] += ax[:nf] * s.dt
    s.vs[:nf] += (ay[:nf] - s.scene.water.gravity) * s.dt


def drift(s):
    """(7): r* = r_t + u* Δt."""
    P = s.particles
    s.xs = P.x + s.us * s.dt
    s.ys = P.y + s.vs * s.dt


def neighbours_predicted(s):
    """Pairs at r*, for the density, the pressure solve and the corrector (the dummies need none:
    their pressure is mirrored)."""
    _inside_or_fail(s, s.xs, s.ys, "predicted position", margin=-s.scene.numerics.dr)
    _pairs_at(s, s.xs, s.ys)


def density_and_surface(s):
    """(5) ρ* at r* for fluid and wall particles; (20) free surface where ρ* < β ρ0, with two
    tests on the fluid's ∇·r* = −Σ_j V_j r_ij·∇_i W_ij (2 where the kernel support is full):
    - not where ∇·r* ≥ ``numerics.interior_divergence``, with the rest volumes V_j = m_j/ρ0: the
      support is full, and a ρ* below β ρ0 there is the particles' disorder inside the water, not
      a surface (ρ* weighs the particle itself a quarter of its sum, W(0), and its nearest
      neighbours most; ∇·r gives the particle itself nothing). Flagged, such a particle would be
      a point of surface pressure deep in the water. On a lattice (cubic spline, h = 1.3 dr) this
      ∇·r is 2.02 inside, 1.90 one row under a flat surface and 1.28 on it. With V_j = m_j/ρ_j
      a droplet of a few particles, their ρ_j a third of ρ0, would count as full;
    - also where ∇·r* < ``numerics.surface_divergence``, with V_j = m_j/ρ_j (Lind et al. 2012):
      two particles pressed together at the surface raise each other's ρ* above β ρ0, and
      without a p = 0 beside them the pressure solve gives them a large negative pressure that
      throws them out."""
    P, n, nf = s.particles, s.scene.numerics, s.n_fluid
    operators.density(s.n_rows, P.m, s.work["w0"], s.pairs.ptr, s.pairs.nbr, s.pairs.w, P.rho)
    s.surface = P.rho < n.beta * s.scene.water.density
    s.surface[s.n_rows:] = False
    if not (n.interior_divergence or n.surface_divergence):
        return
    own, rest = s.work["div_r_own"], s.work["div_r_rest"]
    operators.position_divergence(nf, P.m, P.rho, s.scene.water.density, s.xs, s.ys, s.pairs.ptr,
                                  s.pairs.nbr, s.pairs.gx, s.pairs.gy, own, rest)
    if n.interior_divergence:
        s.surface[:nf] &= rest < n.interior_divergence
    if n.surface_divergence:
        s.surface[:nf] |= own < n.surface_divergence


def pressure_solve(s):
    """(11), then the dummies mirror their wall particles' pressure. The free-surface particles
    carry work["surface_pressure"] (`surface_pressure`)."""
    P, sc = s.particles, s.scene
    s.ppe = s.work["pressure_solver"].solve(s.n_rows, P.m, P.rho, sc.water.density, s.dt, s.surface,
                                            s.pairs, s.us, s.vs, sc.numerics.density_weight, P.p,
                                            s.work["surface_pressure"])
    if s.ppe.residual > max(sc.numerics.tolerance, 1e-12) * 10 or not np.isfinite(s.ppe.residual):
        raise Unstable(f"step {s.step}, t = {s.t:.4f} s: pressure solve did not converge "
                       f"(residual {s.ppe.residual:.3g} after {s.ppe.iterations} iterations)")
    operators.mirror_dummy_pressure(P.p, P.parent, P.y, sc.water.density, sc.water.gravity, s.n_rows)


def corrector(s):
    """(10) Δu** = −∇p/ρ* Δt with the symmetric gradient of Shao & Lo (2003), then (12), (13)."""
    P = s.particles
    operators.pressure_acceleration(s.n_fluid, P.m, P.rho, P.p, s.pairs.ptr, s.pairs.nbr, s.pairs.gx,
                                    s.pairs.gy, s.work["ax"], s.work["ay"])
    _advance(s)


CLOSE_PAIR = 0.8  # / dr: pairs this close get the pair force of the symmetric gradient. Measured on
# the 10 s long run (dr = 0.02 m): without it the run fails at 4.6 s, a particle thrown out of a
# clump just under the surface; with 0.5, 0.6 or 0.8 it completes, and its adaptive-step variant
# fails at 5.6 s with 0.5 and completes with 0.8. With 1.0 (every pair closer than the lattice
# spacing) the hydrostatic tank moves at 0.36 m/s after 1 s; with 0.8 it is the same as without
# the pair force (2.3 mm/s): its settled rows have no pair that close.


def corrected_corrector(s):
    """(10) with the kernel-corrected gradient (`operators.corrected_pressure_acceleration`) over
    the fluid and the wet wall and dummy particles, then (12), (13). A wall particle that is free
    surface by (20) stands for wall beside air: it and its dummies are left out, so that the
    fluid at the waterline is not pushed by the p = 0 of dry wall above it (the hydrostatic tank's
    top corners)."""
    P, nf, nr, wet = s.particles, s.n_fluid, s.n_rows, s.work["wet"]
    wet[nf:nr] = ~s.surface[nf:nr]
    wet[nr:] = wet[P.parent[nr:]]
    close = CLOSE_PAIR * s.scene.numerics.dr
    operators.corrected_pressure_acceleration(nf, P.m, P.rho, s.scene.water.density, P.p,
                                              s.work["surface_pressure"], close**2, s.xs, s.ys, wet,
                                              s.pairs.ptr, s.pairs.nbr, s.pairs.gx, s.pairs.gy,
                                              s.work["ax"], s.work["ay"])
    _advance(s)


def _advance(s):
    """(12) u = u* + Δu**, (13) r = r_t + (u_{t+1} + u_t)/2 Δt, with the pressure acceleration in
    work["ax"], work["ay"]."""
    P, nf = s.particles, s.n_fluid
    ax, ay = s.work["ax"], s.work["ay"]
    u_new = s.us[:nf] + ax[:nf] * s.dt
    v_new = s.vs[:nf] + ay[:nf] * s.dt
    P.x[:nf] += 0.5 * (u_new + P.u[:nf]) * s.dt
    P.y[:nf] += 0.5 * (v_new + P.v[:nf]) * s.dt
    P.u[:nf] = u_new
    P.v[:nf] = v_new


def wall_contact(s):
    """Keep fluid particles at least dr/4 inside the tank walls, removing the velocity into the
    wall. Near the free surface, wall and fluid particles both have the surface pressure and the
    pressure alone does not stop a particle from crossing the wall; the number of particles held
    back in each step is recorded (``wall_contacts``), so how often this acts is part of the
    output."""
    P, nf, L = s.particles, s.n_fluid, s.scene.tank.length
    gap = 0.25 * s.scene.numerics.dr
    x, y, u, v = P.x[:nf], P.y[:nf], P.u[:nf], P.v[:nf]
    left, right, bottom = x < gap, x > L - gap, y < gap
    x[left], u[left] = gap, np.maximum(u[left], 0.0)
    x[right], u[right] = L - gap, np.minimum(u[right], 0.0)
    y[bottom], v[bottom] = gap, np.maximum(v[bottom], 0.0)
    s.work["wall_contacts"] = int(np.count_nonzero(left | right | bottom))


def health_check(s):
    """Stop at the first NaN, particle outside the tank, or speed above the bound."""
    P, nf = s.particles, s.n_fluid
    speed = np.hypot(P.u[:nf], P.v[:nf])
    bad = np.flatnonzero(~np.isfinite(speed) | ~np.isfinite(P.p[:nf]))
    if bad.size:
        raise Unstable(f"step {s.step}, t = {s.t:.4f} s: particle {bad[0]} at ({P.x[bad[0]]:.4f}, "
                       f"{P.y[bad[0]]:.4f}) m has a non-finite velocity or pressure")
    fast = np.flatnonzero(speed > s.work["max_speed"])
    if fast.size:
        i = fast[np.argmax(speed[fast])]
        raise Unstable(f"step {s.step}, t = {s.t:.4f} s: particle {i} at ({P.x[i]:.4f}, {P.y[i]:.4f}) m "
                       f"moves at {speed[i]:.3g} m/s, above the bound {s.work['max_speed']:.3g} m/s")
    _inside_or_fail(s, P.x, P.y, "position")


def _inside_or_fail(s, x, y, what, margin=0.0):
    """Fail if a fluid particle is not inside the tank (shrunk by ``margin``; < 0 widens it)."""
    nf, L, H = s.n_fluid, s.scene.tank.length, s.scene.tank.height
    xf, yf = x[:nf], y[:nf]
    out = np.flatnonzero(~((xf > margin) & (xf < L - margin) & (yf > margin) & (yf < H - margin)))
    if out.size:
        i = out[0]
        raise Unstable(f"step {s.step}, t = {s.t:.4f} s: particle {i} left the tank "
                       f"({what} ({xf[i]:.4f}, {yf[i]:.4f}) m)")


RIGID_STAGES = [neighbours_now, predictor, drift, neighbours_predicted, density_and_surface,
                pressure_solve, corrector, wall_contact, health_check]


class Stepper:
    """Runs the stages of one step in order and keeps the wall time spent in each."""

    def __init__(self, state, stages):
        self.state = state
        self.stages = list(stages)
        self.seconds = {stage.__name__: 0.0 for stage in self.stages}

    def step(self, dt):
        s = self.state
        s.dt = dt
        for stage in self.stages:
            t0 = time.perf_counter()
            stage(s)
            self.seconds[stage.__name__] += time.perf_counter() - t0
        s.t += dt
        s.step += 1


SKIN = 0.2  # Verlet skin / h: 21 % more pairs in each list; a search every few steps


def discretisation(scene):
    """Smoothing length h = (h/dr)·dr, kernel id, the Verlet skin and the cell grid (cells of
    side 2h + skin) over the tank and its walls."""
    n = scene.numerics
    h = n.h_over_dr * n.dr
    skin = SKIN * h
    L, H = scene.tank.length, scene.tank.height
    grid = Grid.covering(-4 * n.dr, -4 * n.dr, L + 4 * n.dr, H + 4 * n.dr, 2 * h + skin)
    return h, KERNELS[n.kernel], skin, grid


def surface_pressure(scene):
    """Pressure on the free-surface particles: 0, as in the paper, for the symmetric gradient,
    which pushes the surface particles out under any constant pressure; ρ0 g dr/2 for the
    corrected gradient, which sees only pressure differences, so that p = 0 falls half a spacing
    above the surface particles' centres, on the free surface itself (where `isph.surface` puts
    it), and the bed pressure of still water is ρ0 g d, not ρ0 g (d − dr/2)."""
    if scene.numerics.pressure_gradient == "symmetric":
        return 0.0
    return 0.5 * scene.water.density * scene.water.gravity * scene.numerics.dr


def make_state(scene, particles):
    """The shared state of a run: discretisation, work arrays, bounds."""
    h, kernel, skin, grid = discretisation(scene)
    P = particles
    max_speed = scene.numerics.max_speed or 10.0 * np.sqrt(scene.water.gravity * scene.tank.height)
    n_fluid = int(np.count_nonzero(P.kind == FLUID))
    work = {"ax": np.zeros(P.n), "ay": np.zeros(P.n), "w0": kernel_value(kernel, 0.0, h),
            "n_fluid": n_fluid, "div_r_own": np.zeros(n_fluid), "div_r_rest": np.zeros(n_fluid),
            "n_rows": int(np.count_nonzero(P.kind != DUMMY)), "max_speed": max_speed, "wall_contacts": 0,
            "wet": np.ones(P.n, bool), "surface_pressure": surface_pressure(scene),
            "pressure_solver": PressureSolver(scene.numerics.solver, scene.numerics.tolerance,
                                              scene.numerics.max_iterations)}
    return State(particles=P, scene=scene, h=h, kernel=kernel, grid=grid, skin=skin, work=work)
