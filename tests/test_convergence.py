"""The observed order and the Richardson limit on manufactured sweeps, whose answers are known."""

import numpy as np
import pytest

from isph.convergence import observed_order, richardson

DR = np.array([0.02, 0.0125, 0.01, 0.008, 0.005])


def test_observed_order_of_an_exact_power_and_its_error():
    p, sigma = observed_order(DR, 3.0 * DR**1.5)
    assert p == pytest.approx(1.5, abs=1e-12) and sigma < 1e-10
    noisy = 3.0 * DR**1.5 * np.array([1.1, 0.9, 1.05, 0.95, 1.0])
    p, sigma = observed_order(DR, noisy)
    assert abs(p - 1.5) < 3 * sigma and 0.01 < sigma < 0.3


def test_richardson_recovers_the_limit_and_brackets_it():
    limit, spread = richardson(DR, 0.97 + 0.4 * DR**2, 2.0, 0.5)
    assert limit == pytest.approx(0.97, abs=1e-12)
    assert 0 < spread < 0.4 * 0.005**2  # the p ± 0.5 limits straddle it by less than the finest term
    assert np.isnan(richardson(DR, DR, np.nan)[0])
