"""The solitary wave of the Euler equations (inviscid, irrotational, steady in its own frame),
computed to round-off: Babenko's equation in a conformal strip, solved on Fourier modes by
Petviashvili's iteration (Clamond & Dutykh 2013, Comput. Fluids 84, 35-38).

In units where d = g = 1, the conformal variable ξ + iζ maps the strip −1 ≤ ζ ≤ 0 onto the water:
the surface ζ = 0 is y = η(ξ) above the still level, the bed ζ = −1 is y = −1. The elevation
satisfies F² C(η) − η = ½ C(η²) + η C(η), with C the operator of symbol k coth k (1 at k = 0) and
F = c/√(gd) the Froude number. The map's derivative at depth ζ is
z'(ξ, ζ) = 1 + Σ_k k η̂_k cosh(k(ζ + 1))/sinh k e^{ikξ} + i Σ_k ik η̂_k sinh(k(ζ + 1))/sinh k e^{ikξ},
and the velocity, in the frame where the water far away is at rest, u − iv = F − F/z'.
"""

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

MODES = 16384  # Fourier modes over the period 2L: spectral accuracy to round-off for a/d ≤ 0.6
LEVELS = 257  # conformal depths at which the velocity is tabulated; linear between them
TOLERANCE = 1e-14  # change of η (in d) between two iterations at which the iteration stops


@dataclass(frozen=True)
class EulerSolitaryWave:
    """The wave of relative amplitude ε = a/d, dimensionless (d = g = 1), crest at x = 0:
    ``froude`` F; the surface (``xs``, ``eta``); and at each of ``LEVELS`` conformal depths
    (rows, from the bed up to the surface) the points (``x``, ``y``) and velocity (``u``, ``v``)."""

    froude: float
    xs: np.ndarray
    eta: np.ndarray
    x: np.ndarray
    y: np.ndarray
    u: np.ndarray
    v: np.ndarray

    def elevation(self, x):
        return np.interp(x, self.xs, self.eta)

    def velocity(self, x, y):
        """(u, v) at points (x, y), y above the still level: linear in x along each conformal
        depth, then linear in y between depths, column by column (points share columns)."""
        x, y = np.broadcast_arrays(np.asarray(x, float), np.asarray(y, float))
        u, v = np.zeros(x.shape), np.zeros(x.shape)
        columns, which = np.unique(x.ravel(), return_inverse=True)
        which = which.reshape(x.shape)
        level_y, level_u, level_v = (np.array([np.interp(columns, xl, fl) for xl, fl in zip(self.x, field)])
                                     for field in (self.y, self.u, self.v))
        for c in range(columns.size):
            at = which == c
            u[at] = np.interp(y[at], level_y[:, c], level_u[:, c])
            v[at] = np.interp(y[at], level_y[:, c], level_v[:, c])
        return u, v


def _babenko(epsilon):
    """η(ξ) on the periodic grid, the Froude number, ξ and the wavenumbers k."""
    from scipy.optimize import brentq  # here, not at the top: every `isph` command imports this
    # module (through the scene's checks), and scipy.optimize is half a second of its start

    f2 = 1.0 + epsilon - epsilon**2 / 20.0 - 3.0 * epsilon**3 / 70.0  # Grimshaw's, to start
    decay = brentq(lambda q: np.sin(q) / q - f2 * np.cos(q), 1e-6, 1.5)  # η ∝ e^{−decay |x|} far out
    half = 17.0 * np.log(10.0) / decay  # η there is 10^-34 of a: the period does not matter
    dxi = 2.0 * half / MODES
    xi = np.arange(1 - MODES // 2, MODES // 2 + 1) * dxi
    k = np.fft.fftfreq(MODES, dxi) * 2.0 * np.pi
    symbol = np.ones(MODES)
    symbol[1:] = k[1:] / np.tanh(k[1:])
    eta = epsilon / np.cosh(0.5 * decay * xi) ** 2  # the KdV wave, to start
    for _ in range(1000):
        eta_hat = np.fft.fft(eta)
        c_eta = np.fft.ifft(symbol * eta_hat).real
        mass = np.sum(eta * (1.0 + c_eta))
        f2 = 1.0 + 1.5 * np.sum((1.0 + c_eta) * eta**2) / mass  # F² = 1 + 3 (potential energy)/mass
        linear = f2 * symbol - 1.0
        nonlinear = 0.5 * symbol * np.fft.fft(eta**2) + np.fft.fft(eta * c_eta)
        # Summed by NumPy, not BLAS's vdot, whose sum changes with its thread count (README, The
        # regression benchmark)
        weight = (np.sum(eta_hat.conj() * linear * eta_hat) / np.sum(eta_hat.conj() * nonlinear)).real ** 2
        new = np.fft.ifft(weight * nonlinear / linear).real
        new *= epsilon / new.max()
        change = np.max(np.abs(new - eta))
        eta = new
        if change < TOLERANCE:
            return eta, np.sqrt(f2), xi, k
    raise RuntimeError(f"the Euler solitary wave of a/d = {epsilon} did not converge")


@lru_cache(maxsize=8)
def euler_solitary_wave(epsilon):
    """The wave of a/d = ε (`EulerSolitaryWave`), computed once per ε."""
    eta, froude, xi, k = _babenko(float(epsilon))
    eta_hat = np.fft.fft(eta)
    mean = eta_hat[0].real / MODES
    wavy, K = k != 0.0, np.abs(k[k != 0.0])
    scale = -np.expm1(-2.0 * K)  # 2 sinh K / e^K
    rows = {name: np.empty((LEVELS, MODES)) for name in ("x", "y", "u", "v")}
    cosh, sinh, slope = np.zeros(MODES), np.zeros(MODES), np.ones(MODES)  # slope: 1 at k = 0
    for row, zeta in enumerate(np.linspace(-1.0, 0.0, LEVELS)):
        # cosh(K(ζ + 1))/sinh K and sinh(K(ζ + 1))/sinh K, K = |k| > 0, written so as not to overflow
        grow, fall = np.exp(K * zeta), np.exp(-K * (zeta + 2.0))
        cosh[wavy], sinh[wavy] = (grow + fall) / scale, (grow - fall) / scale
        slope[wavy] = K * cosh[wavy]
        dx = 1.0 + np.fft.ifft(slope * eta_hat).real
        dy = np.fft.ifft(1j * k * sinh * eta_hat).real
        w = froude - froude / (dx + 1j * dy)
        rows["x"][row] = (1.0 + mean) * xi + np.fft.ifft(-1j * np.sign(k) * cosh * eta_hat).real
        rows["y"][row] = (1.0 + mean) * zeta + mean + np.fft.ifft(sinh * eta_hat).real
        rows["u"][row], rows["v"][row] = w.real, -w.imag
    return EulerSolitaryWave(froude, rows["x"][-1], rows["y"][-1], **rows)


def euler_celerity(a, d, g):
    """c = F √(g d), F the Froude number of the Euler wave of a/d."""
    return euler_solitary_wave(a / d).froude * np.sqrt(g * d)


def euler_elevation(x, t, a, d, x0, g):
    """η(x, t) of the Euler wave of amplitude a on depth d, its crest at x0 at t = 0."""
    wave = euler_solitary_wave(a / d)
    return d * wave.elevation((np.asarray(x, float) - x0 - euler_celerity(a, d, g) * t) / d)


def euler_velocity(x, y, t, a, d, x0, g):
    """(u, v) under the Euler wave, y above the bed."""
    wave = euler_solitary_wave(a / d)
    u, v = wave.velocity((np.asarray(x, float) - x0 - euler_celerity(a, d, g) * t) / d, np.asarray(y, float) / d - 1.0)
    return np.sqrt(g * d) * u, np.sqrt(g * d) * v


def euler_surface_potential(x, a, d, x0, g):
    """φ̃(x) = ∫ (u dx + v dy) along the Euler wave's surface at t = 0, crest at x0, zero far behind
    it: the surface potential that `isph.potential_flow` starts from."""
    wave = euler_solitary_wave(a / d)
    u, v = wave.u[-1], wave.v[-1]
    along = 0.5 * (u[1:] + u[:-1]) * np.diff(wave.xs) + 0.5 * (v[1:] + v[:-1]) * np.diff(wave.y[-1])
    phi = np.concatenate([[0.0], np.cumsum(along)])
    return d * np.sqrt(g * d) * np.interp((np.asarray(x, float) - x0) / d, wave.xs, phi)
