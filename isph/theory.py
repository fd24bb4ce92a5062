"""Results the model is checked against: closed forms (the paper's equation numbers) and the
solitary wave of the Euler equations (`isph.euler_wave`)."""

import numpy as np

from isph.euler_wave import euler_celerity, euler_elevation, euler_velocity


def solitary_celerity(a, d, g):
    """c = √(g(d + a)), with (25)."""
    return np.sqrt(g * (d + a))


def solitary_elevation(x, t, a, d, x0, g):
    """(25) η(x, t) = a sech²(√(3a/(4d³)) (x − x0 − ct)) (Boussinesq; Lo & Shao 2002)."""
    k = np.sqrt(3.0 * a / (4.0 * d**3))
    return a / np.cosh(k * (np.asarray(x) - x0 - solitary_celerity(a, d, g) * t)) ** 2


def synolakis_runup(height, depth, cot_beta):
    """R = 2.831 d √(cot β) (H/d)^(5/4): the highest run-up of a non-breaking solitary wave of
    height H on depth d up a plane beach of slope 1 : cot β (Synolakis 1987, J. Fluid Mech. 185)."""
    return 2.831 * depth * np.sqrt(cot_beta) * (height / depth) ** 1.25


def su_mirie_runup(amplitude, depth):
    """R = d (2ε + ε²/2 + 3ε³/4), ε = a/d: the highest the surface rises at a vertical wall from
    which a solitary wave of height a reflects, to third order (Su & Mirie 1980, J. Fluid Mech. 98:
    509, the head-on collision of two equal waves)."""
    e = amplitude / depth
    return depth * (2.0 * e + 0.5 * e**2 + 0.75 * e**3)


GRIMSHAW_LIMIT = 0.4  # largest a/d for the third-order wave: there its free surface misses the
# Bernoulli condition by 10 % of ρ g a, as much as (25) with the consistent velocity at a/d = 0.25
# (tests/test_theory.py measures both)


def grimshaw_celerity(a, d, g):
    """c = √(g d (1 + ε − ε²/20 − 3ε³/70)), ε = a/d (Grimshaw 1971, third order)."""
    e = a / d
    return np.sqrt(g * d * (1.0 + e - e**2 / 20.0 - 3.0 * e**3 / 70.0))


def _grimshaw_phase(x, t, a, d, x0, g):
    """ε, α d = √(3ε/4)(1 − 5ε/8 + 71ε²/128), and s² = sech²(φ), tanh(φ), φ = α (x − x0 − ct)."""
    e = a / d
    alpha = np.sqrt(0.75 * e) * (1.0 - 5.0 * e / 8.0 + 71.0 * e**2 / 128.0) / d
    phase = alpha * (np.asarray(x, float) - x0 - grimshaw_celerity(a, d, g) * t)
    return e, alpha, 1.0 / np.cosh(phase) ** 2, np.tanh(phase)


def grimshaw_elevation(x, t, a, d, x0, g):
    """η/d = ε s² − (3/4)ε² s² q² + ε³ ((5/8) s² q² − (101/80) s⁴ q²), s = sech, q = tanh of
    α (x − x0 − ct) (Grimshaw 1971; Fenton 1972, third order). Its crest is exactly a."""
    e, _, S, q = _grimshaw_phase(x, t, a, d, x0, g)
    Q = q * q
    return d * (e * S - 0.75 * e**2 * S * Q + e**3 * (5.0 / 8.0 * S * Q - 101.0 / 80.0 * S**2 * Q))


def grimshaw_velocity(x, y, t, a, d, x0, g):
    """(u, v) under the third-order wave, y above the bed, Y = y/d, S = s²:
    u/√(gd) = P0(S) + Y² P1(S) + Y⁴ P2(S) (Grimshaw 1971), with
    P0 = ε S + ε²(S/4 − S²) + ε³(−19/40 S − S²/5 + 6/5 S³),
    P1 = ε²(−3/2 S + 9/4 S²) + ε³(3/2 S + 15/4 S² − 15/2 S³),
    P2 = ε³(3/8 S − 45/16 S² + 45/16 S³);
    v from continuity with v = 0 on the bed,
    v = −∫₀^y ∂u/∂x dy = 2α S q d √(gd) Σ_k Y^(2k+1) P_k'(S)/(2k+1),
    so that the pair is divergence-free to round-off."""
    e, alpha, S, q = _grimshaw_phase(x, t, a, d, x0, g)
    Y = np.asarray(y, float) / d
    P = [e * S + e**2 * (S / 4.0 - S**2) + e**3 * (-19.0 / 40.0 * S - S**2 / 5.0 + 1.2 * S**3),
         e**2 * (-1.5 * S + 2.25 * S**2) + e**3 * (1.5 * S + 3.75 * S**2 - 7.5 * S**3),
         e**3 * (3.0 / 8.0 * S - 45.0 / 16.0 * S**2 + 45.0 / 16.0 * S**3)]
    dP = [e + e**2 * (0.25 - 2.0 * S) + e**3 * (-19.0 / 40.0 - 0.4 * S + 3.6 * S**2),
          e**2 * (-1.5 + 4.5 * S) + e**3 * (1.5 + 7.5 * S - 22.5 * S**2),
          e**3 * (3.0 / 8.0 - 45.0 / 8.0 * S + 135.0 / 16.0 * S**2)]
    scale = np.sqrt(g * d)
    u = scale * (P[0] + Y**2 * P[1] + Y**4 * P[2])
    v = scale * 2.0 * alpha * d * S * q * (Y * dP[0] + Y**3 / 3.0 * dP[1] + Y**5 / 5.0 * dP[2])
    return u, v


SOLITARY_THEORIES = {  # initial.theory: (elevation, celerity) of the wave, the reference of its run
    "paper": (solitary_elevation, solitary_celerity),
    "grimshaw": (grimshaw_elevation, grimshaw_celerity),
    "euler": (euler_elevation, euler_celerity),
}
SOLITARY_VELOCITIES = {  # initial.theory: (u, v)(x, y above the bed, t, a, d, x0, g) of the waves with their own
    "grimshaw": grimshaw_velocity,
    "euler": euler_velocity,
}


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
