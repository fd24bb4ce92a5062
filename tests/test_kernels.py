import numpy as np
import pytest

from isph.kernels import KERNELS, kernel_derivative, kernel_value


@pytest.mark.parametrize("kernel", KERNELS.values())
def test_kernel_integrates_to_one(kernel):
    """∫W dA = 1: the midpoint sum on a grid of spacing h/50 is exact to O((h/50)²)."""
    h, n = 1.0, 50
    k = (np.arange(-2 * n, 2 * n) + 0.5) / n * h
    X, Y = np.meshgrid(k, k)
    total = sum(kernel_value(kernel, float(r), h) for r in np.hypot(X, Y).ravel()) * (h / n) ** 2
    assert total == pytest.approx(1.0, abs=1e-3)


@pytest.mark.parametrize("kernel", KERNELS.values())
def test_derivative_matches_finite_difference_and_is_never_positive(kernel):
    h, eps = 0.013, 1e-8
    for r in np.linspace(0.01, 1.99, 60) * h:
        fd = (kernel_value(kernel, r + eps, h) - kernel_value(kernel, r - eps, h)) / (2 * eps)
        assert kernel_derivative(kernel, r, h) == pytest.approx(fd, rel=1e-5, abs=1e-3)
        assert kernel_derivative(kernel, r, h) <= 0.0
    assert kernel_value(kernel, 2.0 * h, h) == 0.0
