"""One time step of the two-step projection (Cummins & Rudman 1999; Shao & Lo 2003), as a list of
stages; `isph.build.stages_for` says which stages a scene gets, and in what order.

A rigid-bed step, top to bottom:
  predictor (6), (8) → drift (7) → neighbours at r* → density (5) and free surface (20) →
  pressure solve (11) → corrector (10), (12), (13) → wall contact → health check
(with shifting, the shift after the corrector; where the scene asks for them, the surface's
collisions right after the corrector).
Other physics (porous friction, the interface layers) are stages of their own modules, put into
the list by the builder; the stages here never test for them.
"""

import time

import numpy as np

from isph import operators
from isph.health import Unstable, inside_or_fail
from isph.kernels import kernel_value
from isph.pressure import surface_depths


def predictor(s):
    """(6), (8): u* = u_t + (g + (μ/ρ)∇²u) Δt for the fluid particles, over the pairs of the last
    step's r* (at r_0, by `isph.build.build`, for the first step), not pairs refreshed at r_t: their
    kernel terms lag r_t by r_t − r* = (Δu** − Δt a*) Δt/2 and the step's shift, if the scene
    shifts (at most `isph.shifting.MAX_SHIFT`); a refresh fewer a step for the viscous term alone
    (README, Speed)."""
    P, nf, pairs = s.particles, s.n_fluid, s.neighbours.pairs
    operators.viscous_acceleration(nf, P.m, P.rho, P.u, P.v, s.scene.water.viscosity, pairs.ptr, pairs.nbr,
                                   pairs.f, s.ax, s.ay)
    s.us[:] = P.u
    s.vs[:] = P.v
    s.us[:nf] += s.ax[:nf] * s.dt
    s.vs[:nf] += (s.ay[:nf] - s.scene.water.gravity) * s.dt


def drift(s):
    """(7): r* = r_t + u* Δt."""
    P = s.particles
    s.xs[:] = P.x + s.us * s.dt
    s.ys[:] = P.y + s.vs * s.dt


def neighbours_predicted(s):
    """Pairs at r*, for the density, the pressure solve and the corrector (the dummies need none:
    their pressure is mirrored)."""
    inside_or_fail(s, s.xs, s.ys, "predicted position", margin=-s.scene.numerics.dr)
    s.neighbours.update(s.xs, s.ys)


WALL_INTERIOR_DIVERGENCE = 1.95  # the interior test of a wall particle, whose support holds its dummies
# too: at a contact line its ∇·r* reaches 1.90 (the Darcy column's plug edge), on the bed under the
# water it is 2.03 and more where ρ* < β ρ0 (the wall case): README, the numerical method


def density_and_surface(s):
    """(5) ρ* at r* for fluid and wall particles; (20) free surface where ρ* < β ρ0 (the particle's
    rest density, `State.rest_density`), with two
    tests on ∇·r* = −Σ_j V_j r_ij·∇_i W_ij (2 where the kernel support is full):
    - not where ∇·r* ≥ ``numerics.interior_divergence`` (a wall particle: WALL_INTERIOR_DIVERGENCE),
      with the rest volumes V_j = m_j/ρ0_j: the support is full, and a ρ* below β ρ0 there is the
      particles' disorder inside the water, not a surface (a wall particle on the bed so flagged
      held the water over it at the surface's pressure for a step); with V_j = m_j/ρ_j a droplet
      of a few particles would count as full;
    - also where ∇·r* < ``numerics.surface_divergence``, with V_j = m_j/ρ_j (Lind et al. 2012):
      two particles pressed together at the surface raise each other's ρ* above β ρ0; but not in
      a clump, ρ* ≥ ρ0 + m W(0), denser than a particle at rest with another on top of it (which
      such a pair never is): a clump at the surface pressure has nothing to push it apart.
    The reasons and the lattice values of the thresholds are in the README (the numerical method)."""
    P, numerics, nf, pairs = s.particles, s.scene.numerics, s.n_fluid, s.neighbours.pairs
    w0 = kernel_value(s.kernel, 0.0, s.h)
    operators.density(s.n_rows, P.m, w0, pairs.ptr, pairs.nbr, pairs.w, P.rho)
    s.surface[:] = P.rho < numerics.beta * s.rest_density
    s.surface[s.n_rows:] = False
    if not (numerics.interior_divergence or numerics.surface_divergence):
        return
    rows = s.n_rows if numerics.interior_divergence else nf
    operators.position_divergence(rows, P.m / P.rho, P.m / s.rest_density, s.xs, s.ys, pairs.ptr, pairs.nbr,
                                  pairs.gx, pairs.gy, s.div_r_own, s.div_r_rest)
    if numerics.interior_divergence:
        s.surface[:nf] &= s.div_r_rest[:nf] < numerics.interior_divergence
        s.surface[nf:rows] &= s.div_r_rest[nf:rows] < WALL_INTERIOR_DIVERGENCE
    if numerics.surface_divergence:
        clump = P.rho[:nf] >= s.rest_density[:nf] + P.m[:nf] * w0
        s.surface[:nf] |= (s.div_r_own[:nf] < numerics.surface_divergence) & ~clump


def pressure_solve(s):
    """(11), then the dummies mirror their wall particles' pressure. The free-surface particles
    carry ``s.surface_pressure``, ρ0 g dr/2, or with ``numerics.surface_depth = "own"`` ρ0 g δ_i
    at their own depth δ_i under the surface (`pressure.surface_depths`)."""
    P, sc = s.particles, s.scene
    excess = None
    if sc.numerics.surface_depth == "own":
        depth = np.full(s.n_rows, 0.5 * sc.numerics.dr)
        pairs = s.neighbours.pairs
        surface_depths(s.n_fluid, s.surface, P.x, P.y, pairs.ptr, pairs.nbr, pairs.w, kernel_value(s.kernel, 0.0, s.h),
                       sc.numerics.dr, depth)
        excess = sc.water.density * sc.water.gravity * (depth - 0.5 * sc.numerics.dr)
    report = s.pressure.solve(s.n_rows, P.m, P.rho, s.rest_density, s.expansion, sc.water.density, s.dt, s.surface,
                              s.neighbours.pairs, s.us, s.vs, sc.numerics.density_weight, P.p, s.surface_pressure,
                              excess)
    if report.residual > max(sc.numerics.tolerance, 1e-12) * 10 or not np.isfinite(report.residual):
        raise Unstable(f"step {s.step}, t = {s.t:.4f} s: pressure solve did not converge "
                       f"(residual {report.residual:.3g} after {report.iterations} iterations)")
    operators.mirror_dummy_pressure(P.p, P.parent, P.y, sc.water.density, sc.water.gravity, s.n_rows)


def corrector(s):
    """(10) Δu** = −∇p/ρ* Δt with the symmetric gradient of Shao & Lo (2003), then (12), (13)."""
    P, pairs = s.particles, s.neighbours.pairs
    operators.pressure_acceleration(s.n_fluid, P.m, P.rho, P.p, pairs.ptr, pairs.nbr, pairs.gx, pairs.gy,
                                    s.ax, s.ay)
    _advance(s)


CLOSE_PAIR = 0.8  # / dr: pairs this close also get the symmetric pair force. Below 0.8 the 10 s long
# run fails; at 1.0 the hydrostatic tank's settled rows move (README, the numerical method).
CLOSE_PAIR_RAMP = 0.05  # the outer fraction of that distance over which the force grows from zero: without
# it a still tank started off its lattice gathers speed (README, the numerical method).


def corrected_corrector(s):
    """(10) with the kernel-corrected gradient (`operators.corrected_pressure_acceleration`) over
    the fluid and the wet wall and dummy particles, then (12), (13). A wall particle that is free
    surface by (20) stands for wall beside air: it and its dummies are left out, so that the
    fluid at the waterline is not pushed by the surface pressure of dry wall above it."""
    P, nf, nr, wet, pairs = s.particles, s.n_fluid, s.n_rows, s.wet, s.neighbours.pairs
    wet[nf:nr] = ~s.surface[nf:nr]
    wet[nr:] = wet[P.parent[nr:]]
    operators.corrected_pressure_acceleration(nf, P.m, P.m / P.rho, s.scene.water.density, P.p, s.surface_pressure,
                                              _close2(s), CLOSE_PAIR_RAMP, s.xs, s.ys, wet, pairs.ptr, pairs.nbr,
                                              pairs.gx, pairs.gy, s.ax, s.ay)
    _advance(s)


def surface_collisions(s):
    """Two free-surface particles closer than CLOSE_PAIR dr that close on each other stop closing,
    as a perfectly inelastic collision (`operators.surface_collisions`), their positions moved as
    (13) moves them with the changed u_{t+1}: no force acts between two particles at the surface
    pressure, the close-pair force neither, and a splash's fragment of them would close on itself
    until its ρ* makes it a clump, whose pressure then throws a particle (README, the numerical
    method)."""
    P, nf, pairs = s.particles, s.n_fluid, s.neighbours.pairs
    du, dv = np.zeros(nf), np.zeros(nf)
    operators.surface_collisions(nf, P.m, P.x, P.y, P.u, P.v, s.surface, _close2(s), pairs.ptr, pairs.nbr, du, dv)
    P.u[:nf] += du
    P.v[:nf] += dv
    P.x[:nf] += 0.5 * du * s.dt
    P.y[:nf] += 0.5 * dv * s.dt


def _close2(s):
    """(CLOSE_PAIR dr)² per particle, the pair spacing² ∝ 1/n̄ in a block's pores."""
    return (CLOSE_PAIR * s.scene.numerics.dr) ** 2 * (s.scene.water.density / s.rest_density)


def _advance(s):
    """(12) u = u* + Δu**, (13) r = r_t + (u_{t+1} + u_t)/2 Δt, with the pressure acceleration in
    ``s.ax``, ``s.ay``."""
    P, nf = s.particles, s.n_fluid
    u_new = s.us[:nf] + s.ax[:nf] * s.dt
    v_new = s.vs[:nf] + s.ay[:nf] * s.dt
    P.x[:nf] += 0.5 * (u_new + P.u[:nf]) * s.dt
    P.y[:nf] += 0.5 * (v_new + P.v[:nf]) * s.dt
    P.u[:nf] = u_new
    P.v[:nf] = v_new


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
