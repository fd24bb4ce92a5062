"""Algebraic-multigrid preconditioned conjugate gradients for the PPE, with the hierarchy reused
over many steps.

The PPE matrix changes little from one step to the next, so a smoothed-aggregation hierarchy
(pyamg) built at one step stays a good preconditioner for the following ones: each V-cycle
smooths with the current matrix on the finest level (weighted Jacobi, two sweeps before and
after) and corrects with the stored coarse levels. The hierarchy is rebuilt when a solve needs
more than twice the iterations it needed right after the last build.
"""

import numpy as np
import pyamg
import scipy.sparse as sp

from isph.jit import pjit, prange
from isph.sparse import csr_matvec, dot


@pjit
def _jacobi(indptr, indices, data, weight_over_diag, b, x, sweeps, start_from_zero):
    """x ← x + ω D⁻¹ (b − A x), ``sweeps`` times."""
    n = b.size
    r = np.empty(n)
    for sweep in range(sweeps):
        if sweep == 0 and start_from_zero:
            for i in prange(n):
                x[i] = weight_over_diag[i] * b[i]
            continue
        for i in prange(n):
            s = 0.0
            for k in range(indptr[i], indptr[i + 1]):
                s += data[k] * x[indices[k]]
            r[i] = b[i] - s
        for i in prange(n):
            x[i] += weight_over_diag[i] * r[i]


class _Level:
    """One level: its operator, the Jacobi weights ω/D (ω = 4/(3 ρ(D⁻¹A))), and the prolongation
    to it from the next coarser level."""

    def __init__(self, A, P=None):
        self.omega = 4.0 / (3.0 * pyamg.util.linalg.approximate_spectral_radius(sp.diags(1.0 / A.diagonal()) @ A))
        self.set_operator(A)
        self.P = None if P is None else P.tocsr()
        self.R = None if P is None else self.P.T.tocsr()

    def set_operator(self, A):
        self.A = A
        self.weight_over_diag = self.omega / A.diagonal()


def _matvec(M, x):
    out = np.empty(M.shape[0])
    csr_matvec(M.indptr, M.indices, M.data, x, out)
    return out


class AMGSolver:
    """CG preconditioned by a smoothed-aggregation V-cycle, its hierarchy kept between solves."""

    def __init__(self, max_coarse=300):
        self.max_coarse = max_coarse
        self.levels = None
        self.iterations_after_build = 0
        self.builds = 0

    def _build(self, A):
        # pyamg starts its spectral-radius estimates from random vectors: seed them, so that two
        # runs of a scene give identical bits, and leave the caller's random state as it was
        saved = np.random.get_state()
        np.random.seed(0)
        try:
            ml = pyamg.smoothed_aggregation_solver(A, symmetry="hermitian", max_coarse=self.max_coarse)
            self.levels = [_Level(lv.A.tocsr(), getattr(lv, "P", None)) for lv in ml.levels]
        finally:
            np.random.set_state(saved)
        self.coarse_inverse = sp.csr_matrix(np.linalg.inv(self.levels[-1].A.toarray()))
        self.builds += 1

    def _vcycle(self, b, level=0):
        if level == len(self.levels) - 1:
            return _matvec(self.coarse_inverse, b)
        lv = self.levels[level]
        A = lv.A
        x = np.empty(b.size)
        _jacobi(A.indptr, A.indices, A.data, lv.weight_over_diag, b, x, 2, True)
        x += _matvec(lv.P, self._vcycle(_matvec(lv.R, b - _matvec(A, x)), level + 1))
        _jacobi(A.indptr, A.indices, A.data, lv.weight_over_diag, b, x, 2, False)
        return x

    def _pcg(self, A, b, x, rtol, max_iterations):
        bb = dot(b, b)
        if bb == 0.0:
            x[:] = 0.0
            return 0, 0.0
        r = b - _matvec(A, x)
        z = self._vcycle(r)
        d = z.copy()
        rz = dot(r, z)
        rr = dot(r, r)
        it = 0
        while rr > rtol * rtol * bb and it < max_iterations:
            q = _matvec(A, d)
            alpha = rz / dot(d, q)
            x += alpha * d
            r -= alpha * q
            z = self._vcycle(r)
            rz, rz_old = dot(r, z), rz
            rr = dot(r, r)
            d = z + (rz / rz_old) * d
            it += 1
        return it, float(np.sqrt(rr / bb))

    def solve(self, A, b, x, rtol, max_iterations):
        """Solve A x = b in place from the guess x; returns (iterations, relative residual)."""
        if self.levels is None or self.levels[0].A.shape != A.shape:
            self._build(A)
            fresh = True
        else:
            self.levels[0].set_operator(A)
            fresh = False
        it, res = self._pcg(A, b, x, rtol, max_iterations)
        if fresh:
            self.iterations_after_build = it
        elif it > 2 * max(self.iterations_after_build, 5):
            self.levels = None  # rebuild at the next solve
        return it, res
