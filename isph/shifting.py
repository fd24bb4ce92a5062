"""Particle shifting: the Fickian shift of Lind et al. (2012, J. Comput. Phys. 231:1499), which
moves each fluid particle down the gradient of the particle concentration, with its free-surface
treatment and the Taylor correction of the shifted particle's velocity, and with the diffusion
coefficient of Skillen et al. (2013, Comput. Methods Appl. Mech. Engrg. 265:163), which scales
with the particle's own motion over the step:

    δr_i = −D_i ∇C_i,  ∇C_i = Σ_j V_j (1 + R (W_ij / W(dr))^4) ∇_i W_ij,  D_i = A h |u_i| Δt,  R = 0.2,

A = ``numerics.shifting_coefficient``, V_j = m_j/ρ0 over every neighbour (fluid, wall and dummy:
a full support near a wall has ∇C = 0, so nothing is pushed into it). At the free surface and
within a kernel support of it (a particle flagged by (20) or with a flagged neighbour) only the
part of δr along the surface is kept, δr − (δr·n) n with n = −Σ_j V_j ∇_i W_ij / |…| (Lind et
al. 2012): no shift along the normal, so the surface particles are neither pushed out of the
water nor pulled into it. Then u_i ← u_i + δr_i·∇u_i, ∇u_i = Σ_j V_j (u_j − u_i) ⊗ ∇_i W_ij over
the fluid neighbours (the walls' zero velocity is not the flow's), each component held within
its range over the particle and those neighbours: the correction interpolates the velocity to
r_i + δr_i, and an interpolation makes no new extreme (the limiter of Barth & Jespersen 1989).
Why this D, these volumes and the limiter, and what shifting buys: the README (the numerical
method) and the convergence page.
"""

from dataclasses import dataclass

import numpy as np

from isph.jit import pjit, prange
from isph.kernels import kernel_value

TENSILE = 0.2  # R of the anti-clumping term (Lind et al. 2012, after Monaghan 2000), with power 4
MAX_SHIFT = 0.2  # / dr: one step's shift at most, so that no particle jumps past a neighbour or the
# dr/4 gap `isph.walls` keeps from a solid in one step


@dataclass
class Shifting:
    """The stage's work arrays: the latest step's shift of each fluid particle (m), which the tests
    read, and the velocity gradient and bounds of its Taylor correction."""

    dx: np.ndarray
    dy: np.ndarray
    grad: np.ndarray  # rows ∂u/∂x, ∂u/∂y, ∂v/∂x, ∂v/∂y
    bounds: np.ndarray  # rows min u, max u, min v, max v over the particle and its fluid neighbours

    @classmethod
    def of(cls, n_fluid):
        return cls(np.zeros(n_fluid), np.zeros(n_fluid), np.zeros((4, n_fluid)), np.zeros((4, n_fluid)))


@pjit
def shift_vectors(rows, n_fluid, volume, u, v, surface, w_dr, diffusion, cap, ptr, nbr, w, gx, gy, dx, dy,
                  grad, bounds):
    """δr_i (module docstring), with V_j = ``volume[j]`` and D_i = ``diffusion[i]``, into dx, dy;
    ∇u_i into the rows of ``grad`` (∂u/∂x, ∂u/∂y, ∂v/∂x, ∂v/∂y) and the range of u and v over i
    and its fluid neighbours into ``bounds``, for the fluid particles 0..rows-1."""
    for i in prange(rows):
        cx = 0.0
        cy = 0.0
        nx = 0.0
        ny = 0.0
        near = surface[i]
        uxx = 0.0
        uxy = 0.0
        vxx = 0.0
        vxy = 0.0
        umin = u[i]
        umax = u[i]
        vmin = v[i]
        vmax = v[i]
        for k in range(np.uint64(ptr[i]), np.uint64(ptr[i + 1])):
            j = np.uint32(nbr[k])
            vj = volume[j]
            c = vj * (1.0 + TENSILE * (w[k] / w_dr) ** 4)
            cx += c * gx[k]
            cy += c * gy[k]
            nx -= vj * gx[k]
            ny -= vj * gy[k]
            near = near or surface[j]
            if j < n_fluid:
                uxx += vj * (u[j] - u[i]) * gx[k]
                uxy += vj * (u[j] - u[i]) * gy[k]
                vxx += vj * (v[j] - v[i]) * gx[k]
                vxy += vj * (v[j] - v[i]) * gy[k]
                umin = min(umin, u[j])
                umax = max(umax, u[j])
                vmin = min(vmin, v[j])
                vmax = max(vmax, v[j])
        sx = -diffusion[i] * cx
        sy = -diffusion[i] * cy
        norm = np.sqrt(nx * nx + ny * ny)
        if near and norm > 0.0:
            along = (sx * nx + sy * ny) / norm**2
            sx -= along * nx
            sy -= along * ny
        size = np.sqrt(sx * sx + sy * sy)
        if size > cap:
            sx *= cap / size
            sy *= cap / size
        dx[i] = sx
        dy[i] = sy
        grad[0, i] = uxx
        grad[1, i] = uxy
        grad[2, i] = vxx
        grad[3, i] = vxy
        bounds[0, i] = umin
        bounds[1, i] = umax
        bounds[2, i] = vmin
        bounds[3, i] = vmax


def shifting(s):
    """Shift the fluid particles at r_{t+1} (module docstring) and correct their velocity, over the
    corrector's pairs at r*: their kernel terms lag r_{t+1} by O(Δt²), r_{t+1} − r* = (Δu** − Δt a*)
    Δt/2, as the predictor's do (`isph.stepper.predictor`); a refresh at r_{t+1} fewer a step
    (README, Speed)."""
    P, nf, numerics, sh = s.particles, s.n_fluid, s.scene.numerics, s.shifting
    pairs = s.neighbours.pairs
    diffusion = numerics.shifting_coefficient * s.h * s.dt * np.hypot(P.u[:nf], P.v[:nf])
    shift_vectors(nf, nf, P.m / s.scene.water.density, P.u, P.v, s.surface, kernel_value(s.kernel, numerics.dr, s.h),
                  diffusion, MAX_SHIFT * numerics.dr, pairs.ptr, pairs.nbr, pairs.w,
                  pairs.gx, pairs.gy, sh.dx, sh.dy, sh.grad, sh.bounds)
    P.x[:nf] += sh.dx
    P.y[:nf] += sh.dy
    P.u[:nf] = np.clip(P.u[:nf] + sh.dx * sh.grad[0] + sh.dy * sh.grad[1], sh.bounds[0], sh.bounds[1])
    P.v[:nf] = np.clip(P.v[:nf] + sh.dx * sh.grad[2] + sh.dy * sh.grad[3], sh.bounds[2], sh.bounds[3])
