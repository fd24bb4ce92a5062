"""Particle shifting: the Fickian shift of Lind et al. (2012, J. Comput. Phys. 231:1499) that
moves each fluid particle down the gradient of the particle concentration, with its free-surface
treatment and the Taylor correction of the shifted particle's velocity.

    δr_i = −D ∇C_i,  ∇C_i = Σ_j V_j (1 + R (W_ij / W(dr))^4) ∇_i W_ij,  D = A h²,  R = 0.2,

V_j = m_j/ρ_j over every neighbour (fluid, wall and dummy: a full support near a wall has
∇C = 0, so nothing is pushed into it). At the free surface and within a kernel support of it
(a particle flagged by (20) or with a flagged neighbour) only the part of δr along the surface
is kept, δr − (δr·n) n with n = −Σ_j V_j ∇_i W_ij / |…| (Lind et al. 2012, §3.2): no shift
along the normal, so the surface particles are neither pushed out of the water nor pulled
into it. Then u_i ← u_i + δr_i·∇u_i, ∇u_i = Σ_j V_j (u_j − u_i) ⊗ ∇_i W_ij over the fluid
neighbours (the walls' zero velocity is not the flow's). Why and what it buys: the convergence page.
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
    """The shift of each fluid particle in the latest step (m), kept for the output's record."""

    dx: np.ndarray
    dy: np.ndarray

    @classmethod
    def of(cls, n_fluid):
        return cls(np.zeros(n_fluid), np.zeros(n_fluid))


@pjit
def shift_vectors(rows, n_fluid, m, rho, u, v, surface, w_dr, diffusion, cap, ptr, nbr, w, gx, gy, dx, dy,
                  du, dv):
    """δr_i (module docstring) into dx, dy and the Taylor correction δr_i·∇u_i into du, dv, for the
    fluid particles 0..rows-1; the positions are left to the caller."""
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
        for k in range(np.uint64(ptr[i]), np.uint64(ptr[i + 1])):
            j = np.uint32(nbr[k])
            vj = m[j] / rho[j]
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
        sx = -diffusion * cx
        sy = -diffusion * cy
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
        du[i] = sx * uxx + sy * uxy
        dv[i] = sx * vxx + sy * vxy


def shifting(s):
    """Shift the fluid particles at r_{t+1} (module docstring) and correct their velocity."""
    P, nf, numerics = s.particles, s.n_fluid, s.scene.numerics
    pairs = s.neighbours.update(P.x, P.y)
    du, dv = np.empty(nf), np.empty(nf)
    shift_vectors(nf, nf, P.m, P.rho, P.u, P.v, s.surface, kernel_value(s.kernel, numerics.dr, s.h),
                  numerics.shifting_coefficient * s.h**2, MAX_SHIFT * numerics.dr, pairs.ptr, pairs.nbr, pairs.w,
                  pairs.gx, pairs.gy, s.shifting.dx, s.shifting.dy, du, dv)
    P.x[:nf] += s.shifting.dx
    P.y[:nf] += s.shifting.dy
    P.u[:nf] += du
    P.v[:nf] += dv
