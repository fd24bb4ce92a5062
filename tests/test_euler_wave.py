"""The Euler equations' solitary wave (isph.euler_wave) against what a steady solution must satisfy,
and against the third-order wave where that is accurate."""

import numpy as np
import pytest

from isph.euler_wave import euler_celerity, euler_elevation, euler_velocity
from isph.theory import grimshaw_celerity, grimshaw_elevation

D, G = 0.2, 9.8  # the validation case's depth


def surface_misfits(e):
    """Largest kinematic (u − c) η_x − v and Bernoulli ½|u − c|² + g η − ½ c² misfits on the free
    surface, in the wave's frame, over g a and a: what the fields as a run reads them give."""
    a, c = e * D, float(euler_celerity(e * D, D, G))
    x = np.linspace(-3.0, 3.0, 6001)
    eta = euler_elevation(x, 0.0, a, D, 0.0, G)
    u, v = euler_velocity(x, D + eta, 0.0, a, D, 0.0, G)
    kinematic = (u - c) * np.gradient(eta, x) - v
    bernoulli = 0.5 * ((u - c) ** 2 + v**2) + G * eta - 0.5 * c**2
    return np.abs(kinematic).max() / np.sqrt(G * D) / e, np.abs(bernoulli).max() / (G * a)


@pytest.mark.parametrize("e", [0.1, 0.3, 0.6])
def test_the_surface_conditions_hold_to_the_interpolation(e):
    """Both misfits are what reading the tabulated wave between its points leaves: Bernoulli's under
    10⁻⁵ g a (measured 5e-8, 3e-7, 4e-6; the third-order wave misses it by 4.9 % at a/d = 0.3,
    test_theory.py); the kinematic one under 10⁻³ √(gd) ε, the bound on the slope of η read
    linearly between points dξ apart, dξ η''/2 (measured 2e-5, 2e-4, 2e-4)."""
    kinematic, bernoulli = surface_misfits(e)
    assert kinematic < 1e-3 and bernoulli < 1e-5, (kinematic, bernoulli)


def test_the_flux_in_the_wave_frame_is_uniform_and_the_bed_a_streamline():
    """Steady in the wave's frame: ∫₀^(d+η) u dy = c η through every section, and v = 0 on the bed,
    to the quadrature of the tabulated levels (measured under 2e-6 c a)."""
    a = 0.3 * D
    c = float(euler_celerity(a, D, G))
    for x in (0.0, 0.1, 0.3, 0.8):
        eta = float(euler_elevation(x, 0.0, a, D, 0.0, G))
        y = np.linspace(0.0, D + eta, 4001)
        u, v = euler_velocity(np.full_like(y, x), y, 0.0, a, D, 0.0, G)
        assert abs(np.trapezoid(u, y) - c * eta) < 1e-5 * c * a
        assert abs(v[0]) < 1e-12


def test_the_crest_is_a_and_a_low_wave_is_the_third_order_one():
    """The crest is a; at a/d = 0.05 the profile and celerity differ from Grimshaw's by O(ε⁴)
    (his third order's truncation: ε⁴ = 6e-6), at a/d = 0.3 by more (his misfit)."""
    for e in (0.05, 0.3):
        assert float(euler_elevation(0.0, 0.0, e * D, D, 0.0, G)) == pytest.approx(e * D, rel=1e-12)
    e = 0.05
    x = np.linspace(-2.0, 2.0, 401)
    diff = euler_elevation(x, 0.0, e * D, D, 0.0, G) - grimshaw_elevation(x, 0.0, e * D, D, 0.0, G)
    assert np.abs(diff).max() / D < e**4
    assert float(euler_celerity(e * D, D, G)) == pytest.approx(float(grimshaw_celerity(e * D, D, G)), rel=e**4)
    assert abs(float(euler_celerity(0.3 * D, D, G)) / float(grimshaw_celerity(0.3 * D, D, G)) - 1.0) > 1e-4


def test_the_wave_travels_at_its_celerity():
    """η(x, t) is the crest moved by c t."""
    a, c = 0.3 * D, float(euler_celerity(0.3 * D, D, G))
    x = np.linspace(0.0, 3.0, 31)
    assert np.allclose(euler_elevation(x, 0.5, a, D, 1.0, G), euler_elevation(x - c * 0.5, 0.0, a, D, 1.0, G))
