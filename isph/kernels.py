"""Smoothing kernels W(r, h) in 2-D and their radial derivatives, both of support 2h.

Interpolation (3): f(r) = ∫ f(r') W(|r - r'|, h) dr'. Kernels are chosen by integer id so that
they can be passed into compiled pair loops.
"""

import math

from isph.jit import jit

CUBIC_SPLINE = 0
WENDLAND_C2 = 1
KERNELS = {"cubic": CUBIC_SPLINE, "wendland": WENDLAND_C2}


@jit
def kernel_value(kind, r, h):
    """W(r, h): cubic spline (Monaghan 1992, σ = 10/(7πh²)) or Wendland C2 (σ = 7/(4πh²))."""
    q = r / h
    if kind == CUBIC_SPLINE:
        sigma = 10.0 / (7.0 * math.pi * h * h)
        if q < 1.0:
            return sigma * (1.0 - 1.5 * q * q + 0.75 * q * q * q)
        if q < 2.0:
            return sigma * 0.25 * (2.0 - q) ** 3
        return 0.0
    sigma = 7.0 / (4.0 * math.pi * h * h)
    if q < 2.0:
        return sigma * (1.0 - 0.5 * q) ** 4 * (2.0 * q + 1.0)
    return 0.0


@jit
def kernel_derivative(kind, r, h):
    """dW/dr (≤ 0), so that ∇_i W_ij = dW/dr · r_ij / |r_ij|."""
    q = r / h
    if kind == CUBIC_SPLINE:
        sigma = 10.0 / (7.0 * math.pi * h * h)
        if q < 1.0:
            return sigma / h * (-3.0 * q + 2.25 * q * q)
        if q < 2.0:
            return -sigma / h * 0.75 * (2.0 - q) ** 2
        return 0.0
    sigma = 7.0 / (4.0 * math.pi * h * h)
    if q < 2.0:
        return -sigma / h * 5.0 * q * (1.0 - 0.5 * q) ** 3
    return 0.0
