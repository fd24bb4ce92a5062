"""Closed-form results the model is checked against (the paper's equation numbers)."""

import numpy as np


def solitary_celerity(a, d, g):
    """c = √(g(d + a)), with (25)."""
    return np.sqrt(g * (d + a))


def solitary_elevation(x, t, a, d, x0, g):
    """(25) η(x, t) = a sech²(√(3a/(4d³)) (x − x0 − ct)) (Boussinesq; Lo & Shao 2002)."""
    k = np.sqrt(3.0 * a / (4.0 * d**3))
    return a / np.cosh(k * (np.asarray(x) - x0 - solitary_celerity(a, d, g) * t)) ** 2


def mean_relative_error(model, reference):
    """Mean over samples of |model − reference| / reference, in per cent (the paper's measure)."""
    model, reference = np.asarray(model, float), np.asarray(reference, float)
    return float(100.0 * np.mean(np.abs(model - reference) / np.abs(reference)))


D0_MM = 10.0  # d0 of (18), in mm: reproduces the paper's k_p = 0.102e-7 m², c_f = 0.51


def permeability(porosity, grain_diameter):
    """(18) k_p = 1.643e-7 [d(mm)/d0]^1.57 n³/(1 − n)² (m²)."""
    return 1.643e-7 * (1000.0 * grain_diameter / D0_MM) ** 1.57 * porosity**3 / (1.0 - porosity) ** 2


def forchheimer(porosity, grain_diameter, k_p):
    """(19) c_f = 100 [d (n/k_p)^½]^−1.5, d in m."""
    return 100.0 * (grain_diameter * np.sqrt(porosity / k_p)) ** -1.5


def hydraulic_conductivity(k_p, nu, g):
    """K = k_p g / ν (m/s)."""
    return k_p * g / nu


def porous_decay_coefficient(H_i, h0, h_p, K, g):
    """(28a) c_s = 0.4 (K/c0)(h_p/h0) with (28b) c0 = √(g h0)(1 + H_i/(2 h0))."""
    c0 = np.sqrt(g * h0) * (1.0 + H_i / (2.0 * h0))
    return 0.4 * (K / c0) * (h_p / h0)


def porous_wave_height(x, H_i, h0, h_p, K, g):
    """(27) H = H_i / (1 + c_s (H_i/h0)(x/h0)), x the distance travelled over the porous bed."""
    c_s = porous_decay_coefficient(H_i, h0, h_p, K, g)
    return H_i / (1.0 + c_s * (H_i / h0) * (np.asarray(x) / h0))
