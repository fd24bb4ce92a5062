import numpy as np

from isph.neighbours import Grid, find_pairs


def test_pairs_match_brute_force():
    rng = np.random.default_rng(1)
    x, y = rng.uniform(0, 0.3, 800), rng.uniform(0, 0.2, 800)
    h = 0.013
    pairs = find_pairs(x, y, h, 0, Grid.covering(-0.01, -0.01, 0.31, 0.21, h))
    d2 = (x[:, None] - x[None, :]) ** 2 + (y[:, None] - y[None, :]) ** 2
    for i in range(x.size):
        expected = set(np.flatnonzero((d2[i] < 4 * h * h) & (np.arange(x.size) != i)))
        assert set(pairs.nbr[pairs.ptr[i]:pairs.ptr[i + 1]]) == expected
    # ∇_i W_ij points from j to i scaled by dW/dr < 0, so it is antiparallel to r_ij
    i = np.repeat(np.arange(x.size), np.diff(pairs.ptr))
    dot = (x[i] - x[pairs.nbr]) * pairs.gx + (y[i] - y[pairs.nbr]) * pairs.gy
    assert np.all(dot <= 0)
