"""The pressure Poisson equation (11) and its solution.

(11) ∇·(∇p/ρ*)_i = (ρ0_i − ρ*_i)/(ρ*_i Δt²), with the Shao & Lo (2003) Laplacian
∇·(∇p/ρ)_i = Σ_j 8 m_j/(ρ_i + ρ_j)² · r_ij·∇_i W_ij/(|r_ij|² + η²) · (p_i − p_j).
ρ0_i is the particle's rest density: the water's ρ0, or n̄_i ρ0 where a porous block's pores hold
the water (`isph.porous.pore_density`); there the velocity correction is −∇p/ρ0 (the water's own
density, not the apparent n̄ ρ0 of the kernel sum), so each pair's term is weighed by
n̄_ij = (ρ0_i + ρ0_j)/(2 ρ0), 1 in open water.
Multiplying row i by −m_i makes the matrix symmetric positive definite:
K_ij = −8 n̄_ij m_i m_j F_ij/(ρ_i + ρ_j)² ≥ 0, Σ_j K_ij (p_i − p_j) = m_i (ρ*_i − ρ0_i)/(ρ*_i Δt²).
Unknowns are the fluid and wall particles (rows 0..rows-1); free-surface particles (20) are
identity rows with their given pressure, and their columns move to the other rows' right-hand sides.
"""

import time
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from isph.amg import AMGSolver, pcg_jacobi
from isph.jit import pjit, prange


@pjit
def surface_depths(n_fluid, surface, x, y, ptr, nbr, w, w0, dr, depth):
    """Each free-surface fluid particle's depth under the surface it stands for: half the distance
    to its nearest fluid particle that is not free surface, at most dr (dr/2 on the lattice; more
    under a crest, whose columns are stretched upwards), averaged with the kernel W (``w`` a pair's,
    ``w0`` W(0)) over the particle and its free-surface neighbours: the depth changes over a wave,
    not from one particle to the next, and the particles' jitter, unsmoothed, stirs the still tank
    (README, the numerical method). Other entries are left as they are."""
    half = np.zeros(n_fluid)
    for i in prange(n_fluid):
        if not surface[i]:
            continue
        nearest = 4.0 * dr * dr
        for k in range(np.uint64(ptr[i]), np.uint64(ptr[i + 1])):
            j = np.uint32(nbr[k])
            if j < n_fluid and not surface[j]:
                nearest = min(nearest, (x[i] - x[j]) ** 2 + (y[i] - y[j]) ** 2)
        half[i] = 0.5 * np.sqrt(nearest)
    for i in prange(n_fluid):
        if not surface[i]:
            continue
        total = w0 * half[i]
        weight = w0
        for k in range(np.uint64(ptr[i]), np.uint64(ptr[i + 1])):
            j = np.uint32(nbr[k])
            if j < n_fluid and surface[j]:
                total += w[k] * half[j]
                weight += w[k]
        depth[i] = total / weight


@pjit
def assemble(rows, m, rho, rest, expansion, rho0, dt, surface, ptr, nbr, f, gx, gy, us, vs, alpha, excess):
    """CSR arrays (indptr, indices: int32; data; the diagonal first in each row) and right-hand
    side of the symmetric PPE; ``excess``: the free-surface rows' pressure over the uniform one
    (`PressureSolver.solve`), which the rows beside them carry to their right-hand sides.

    Source: α (ρ0_i − ρ*)/(ρ* Δt²) + (1 − α) (∇·u* − e_i)/Δt; α = 1 is (11), α < 1 blends in the
    velocity-divergence source of Cummins & Rudman (1999) (Asai et al. 2012 use α ≈ 0.01),
    with ∇·u*_i = −(1/ρ_i) Σ_j m_j (u*_i − u*_j)·∇_i W_ij, and e_i = −D ln ρ0_i/Dt the divergence
    that the particle's changing rest density asks for (``expansion``: 0 in open water).
    """
    count = np.zeros(rows + 1, np.int64)
    for i in prange(rows):
        c = 1
        if not surface[i]:
            for k in range(np.uint64(ptr[i]), np.uint64(ptr[i + 1])):
                j = np.uint32(nbr[k])
                if j < rows and not surface[j] and f[k] != 0.0:  # f = 0: a skin pair (isph.neighbours)
                    c += 1
        count[i + 1] = c
    indptr = np.cumsum(count).astype(np.int32)
    indices = np.empty(indptr[rows], np.int32)
    data = np.empty(indptr[rows])
    b = np.zeros(rows)
    for i in prange(rows):
        s = indptr[i]
        indices[s] = i
        if surface[i]:
            data[s] = 1.0
            continue
        diag = 0.0
        div = 0.0
        boundary = 0.0
        q = s + 1
        for k in range(np.uint64(ptr[i]), np.uint64(ptr[i + 1])):
            j = np.uint32(nbr[k])
            div -= m[j] * ((us[i] - us[j]) * gx[k] + (vs[i] - vs[j]) * gy[k])
            if j < rows and f[k] != 0.0:
                kij = -8.0 * m[i] * m[j] * f[k] * ((rest[i] + rest[j]) / (2.0 * rho0)) / (rho[i] + rho[j]) ** 2
                diag += kij
                if not surface[j]:
                    indices[q] = j
                    data[q] = -kij
                    q += 1
                else:
                    boundary += kij * excess[j]
        data[s] = diag
        source = (alpha * (rest[i] - rho[i]) / (rho[i] * dt * dt)
                  + (1.0 - alpha) * (div - rho[i] * expansion[i]) / (rho[i] * dt))
        b[i] = -m[i] * source + boundary
    return indptr, indices, data, b


@dataclass
class SolveReport:
    iterations: int
    residual: float
    assemble_seconds: float
    setup_seconds: float  # building the AMG hierarchy, when this solve rebuilt it
    solve_seconds: float  # the rest of the solve


class PressureSolver:
    """Assembles and solves the PPE each step with one method: "amg" (CG preconditioned by a
    reused smoothed-aggregation hierarchy, isph.amg), "cg" (CG with a Jacobi preconditioner) or
    "direct" (SuperLU), warm-started from the last pressure; ``report`` is the latest solve's."""

    def __init__(self, method, rtol, max_iterations):
        self.method, self.rtol, self.max_iterations = method, rtol, max_iterations
        self.amg = AMGSolver() if method == "amg" else None
        self.report = None

    def solve(self, rows, m, rho, rest, expansion, rho0, dt, surface, pairs, us, vs, alpha, p, p_surface=0.0,
              excess=None):
        """Pressure for rows 0..rows-1 into p[:rows], with the rest densities ``rest``, their
        ``expansion`` (`assemble`) and the water's density ``rho0``; free-surface rows get exactly
        ``p_surface`` plus their ``excess`` (none: 0). Each row's off-diagonal entries plus its
        free-surface neighbours' sum to minus its diagonal, so the solution with the surface at
        p_surface is the one with it at 0, plus p_surface. Returns the `SolveReport`, also kept as
        ``report``."""
        t0 = time.perf_counter()
        indptr, indices, data, b = assemble(rows, m, rho, rest, expansion, rho0, dt, surface, pairs.ptr, pairs.nbr,
                                            pairs.f, pairs.gx, pairs.gy, us, vs, alpha,
                                            np.zeros(rows) if excess is None else excess)
        t1 = time.perf_counter()
        built = self.amg.build_seconds if self.amg else 0.0
        x = p[:rows]  # a view: the solvers update p in place
        x -= p_surface
        x[surface[:rows]] = 0.0
        A = sp.csr_matrix((data, indices, indptr), shape=(rows, rows))
        if self.method == "cg":
            iterations, residual = pcg_jacobi(A, b, x, self.rtol, self.max_iterations)
        elif self.method == "amg":
            iterations, residual = self.amg.solve(A, b, x, self.rtol, self.max_iterations)
        else:
            x[:] = spla.spsolve(A.tocsc(), b)
            iterations = 1
            residual = float(np.linalg.norm(b - A @ x) / max(np.linalg.norm(b), 1e-300))
        x += p_surface
        if excess is not None:
            x[surface[:rows]] += excess[surface[:rows]]
        setup = (self.amg.build_seconds if self.amg else 0.0) - built
        self.report = SolveReport(int(iterations), float(residual), t1 - t0, setup, time.perf_counter() - t1 - setup)
        return self.report
