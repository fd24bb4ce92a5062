"""The third-order solitary wave (Grimshaw 1971) against what a steady solution of the Euler
equations must satisfy, and against the paper's first-order (25) for a low wave."""

import numpy as np
import pytest

from isph.theory import (GRIMSHAW_LIMIT, grimshaw_celerity, grimshaw_elevation, grimshaw_velocity,
                         solitary_elevation)

D, G = 1.0, 1.0  # the residuals below are in units of d and g d


def surface_residuals(e, elevation=grimshaw_elevation):
    """Largest kinematic (u − c) η_x − v and Bernoulli ½|u − c|² + g η − ½ c² misfits on the free
    surface of the wave of a/d = e in its own frame, divided by a."""
    a, c = e * D, float(grimshaw_celerity(e * D, D, G))
    x = np.linspace(-8.0, 8.0, 8001) / np.sqrt(e)
    eta = elevation(x, 0.0, a, D, 0.0, G)
    u, v = grimshaw_velocity(x, D + eta, 0.0, a, D, 0.0, G)
    kinematic = (u - c) * np.gradient(eta, x) - v
    bernoulli = 0.5 * ((u - c) ** 2 + v**2) + G * eta - 0.5 * c**2
    return np.abs(kinematic).max() / a, np.abs(bernoulli).max() / a


def test_surface_conditions_hold_to_third_order():
    """A third-order solution leaves misfits of O(ε⁴): their observed order (ε = 0.05 → 0.1) is
    3.96 for Bernoulli's, 4.6 for the kinematic one; a wrong second- or third-order coefficient
    would give 2 or 3."""
    lo, hi = surface_residuals(0.05), surface_residuals(0.1)
    orders = [np.log2(h * 0.1 / (l * 0.05)) for l, h in zip(lo, hi)]
    assert min(orders) > 3.5, orders


def test_the_limit_is_where_bernoulli_misses_by_a_tenth():
    """GRIMSHAW_LIMIT (a/d = 0.4): Bernoulli's misfit there is 10 % of g a (measured 0.104); at the
    validation wave, a/d = 0.3, it is 4.9 %."""
    assert surface_residuals(GRIMSHAW_LIMIT)[1] == pytest.approx(0.104, abs=0.005)
    assert surface_residuals(0.3)[1] < 0.05


def test_velocity_is_divergence_free_and_irrotational_to_its_order():
    """v comes from continuity, so ∂u/∂x + ∂v/∂y vanishes to the finite differences' error; the
    vorticity ∂u/∂y − ∂v/∂x is what the truncation leaves of irrotational flow, of O(ε⁴) (measured
    order 3.9 over ε = 0.05 → 0.1; a wrong Y² coefficient would leave O(ε²·⁵))."""
    def curl_and_div(e):
        a, k = e * D, 1e-5
        x = np.linspace(-4.0, 4.0, 401) / np.sqrt(e)
        y = 0.7 * D
        dudx = (grimshaw_velocity(x + k, y, 0, a, D, 0, G)[0] - grimshaw_velocity(x - k, y, 0, a, D, 0, G)[0]) / (2 * k)
        dvdy = (grimshaw_velocity(x, y + k, 0, a, D, 0, G)[1] - grimshaw_velocity(x, y - k, 0, a, D, 0, G)[1]) / (2 * k)
        dudy = (grimshaw_velocity(x, y + k, 0, a, D, 0, G)[0] - grimshaw_velocity(x, y - k, 0, a, D, 0, G)[0]) / (2 * k)
        dvdx = (grimshaw_velocity(x + k, y, 0, a, D, 0, G)[1] - grimshaw_velocity(x - k, y, 0, a, D, 0, G)[1]) / (2 * k)
        return np.abs(dudx + dvdy).max() / np.abs(dudx).max(), np.abs(dudy - dvdx).max()
    (div_lo, curl_lo), (div_hi, curl_hi) = curl_and_div(0.05), curl_and_div(0.1)
    assert max(div_lo, div_hi) < 1e-6
    assert np.log2(curl_hi / curl_lo) > 3.5


def test_mass_flux_in_the_wave_frame_is_uniform():
    """Steady flow in the frame of the wave carries the same flux through every section:
    ∫₀^(d+η) u dy = c η, to the truncation error (measured 7.4e-4 c a at a/d = 0.1, under the crest)."""
    e = 0.1
    a, c = e * D, float(grimshaw_celerity(e * D, D, G))
    for x in (0.0, 1.0, 3.0, 6.0):
        eta = float(grimshaw_elevation(x, 0.0, a, D, 0.0, G))
        y = np.linspace(0.0, D + eta, 2001)
        flux = np.trapezoid(grimshaw_velocity(x, y, 0.0, a, D, 0.0, G)[0], y)
        assert abs(flux - c * eta) < 2e-3 * c * a


def test_crest_is_a_and_a_low_wave_is_the_first_order_one():
    """The crest is a exactly; for a low wave the profile tends to (25): the largest difference
    over a is O(ε), measured 0.22 % at a/d = 0.01 (and the celerities agree to ε²/20)."""
    for e in (0.01, 0.3):
        assert float(grimshaw_elevation(0.0, 0.0, e * D, D, 0.0, G)) == pytest.approx(e * D, rel=1e-12)
    e = 0.01
    x = np.linspace(-30.0, 30.0, 3001)
    diff = grimshaw_elevation(x, 0, e, D, 0, G) - solitary_elevation(x, 0, e, D, 0, G)
    assert np.abs(diff).max() / e < 0.5 * e
    assert float(grimshaw_celerity(e, D, G)) == pytest.approx(np.sqrt(G * (D + e)), rel=e**2 / 20 + 1e-6)
