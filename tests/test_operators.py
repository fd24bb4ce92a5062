"""SPH operators and the pressure Poisson equation on manufactured fields over a regular lattice."""

import numpy as np
import pytest
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from isph.neighbours import Grid, find_pairs
from isph.operators import pressure_acceleration
from isph.particles import lattice_mass
from isph.pressure import PressureSolver, assemble

DR, RHO0 = 0.01, 1000.0
H = 1.3 * DR


def lattice(n=40):
    X, Y = np.meshgrid((np.arange(n) + 0.5) * DR, (np.arange(n) + 0.5) * DR, indexing="ij")
    x, y = X.ravel(), Y.ravel()
    pairs = find_pairs(x, y, H, 0, Grid.covering(-0.05, -0.05, n * DR + 0.05, n * DR + 0.05, 2 * H))
    m = np.full(x.size, lattice_mass(RHO0, DR, H, 0))
    inner = (x > 0.1) & (x < n * DR - 0.1) & (y > 0.1) & (y < n * DR - 0.1)
    return x, y, pairs, m, inner


def test_laplacian_of_quadratic_field():
    """Shao & Lo Laplacian of p = ρ0 (x² + 2y²): ∇·(∇p/ρ) = 6, exact for quadratics on a lattice."""
    x, y, pairs, m, inner = lattice()
    n = x.size
    zeros = np.zeros(n)
    indptr, indices, data, _ = assemble(n, m, np.full(n, RHO0), RHO0, 1e-3, np.zeros(n, bool),
                                        pairs.ptr, pairs.nbr, pairs.f, pairs.gx, pairs.gy, zeros, zeros, 1.0)
    A = sp.csr_matrix((data, indices, indptr), shape=(n, n))
    laplacian = -(A @ (RHO0 * (x**2 + 2 * y**2))) / m
    assert laplacian[inner] == pytest.approx(6.0, rel=1e-3)
    assert abs(A - A.T).max() == 0.0


def test_pressure_gradient_of_hydrostatic_field():
    """−∇p/ρ for p = ρ0 g (0.4 − y) is (0, g); the lattice sum puts the SPH value within 1.5 %."""
    x, y, pairs, m, inner = lattice()
    n = x.size
    ax, ay = np.zeros(n), np.zeros(n)
    pressure_acceleration(n, m, np.full(n, RHO0), RHO0 * 9.8 * (0.4 - y), pairs.ptr, pairs.nbr,
                          pairs.gx, pairs.gy, ax, ay)
    assert ay[inner] == pytest.approx(9.8, rel=0.015)
    assert np.abs(ax[inner]).max() < 1e-9


@pytest.mark.parametrize("method", ["cg", "amg", "direct"])
def test_ppe_solvers_agree_with_sparse_direct(method):
    """Each solver reaches its tolerance, and its pressure matches SuperLU to that tolerance."""
    x, y, pairs, m, inner = lattice(30)
    n = x.size
    rng = np.random.default_rng(0)
    rho = RHO0 * (1 + 0.002 * rng.standard_normal(n))
    surface = y > 0.28  # top row: Dirichlet p = 0
    zeros = np.zeros(n)
    p = np.zeros(n)
    report = PressureSolver(method, 1e-8, 5000).solve(n, m, rho, RHO0, 1e-3, surface, pairs, zeros, zeros, 1.0, p)
    indptr, indices, data, b = assemble(n, m, rho, RHO0, 1e-3, surface, pairs.ptr, pairs.nbr, pairs.f,
                                        pairs.gx, pairs.gy, zeros, zeros, 1.0)
    exact = spla.spsolve(sp.csr_matrix((data, indices, indptr), shape=(n, n)).tocsc(), b)
    assert report.residual < 1e-7
    assert np.abs(p - exact).max() < 1e-5 * np.abs(exact).max()
    assert np.all(p[surface] == 0.0)
