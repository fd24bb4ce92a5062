import numpy as np
import pytest

from isph.neighbours import Grid, NeighbourList, PairBuffers, find_pairs, refresh_pairs

H = 0.013


def cloud(seed=1, n=800):
    rng = np.random.default_rng(seed)
    return rng.uniform(0, 0.3, n), rng.uniform(0, 0.2, n)


def grid(skin=0.0):
    return Grid.covering(-0.01, -0.01, 0.31, 0.21, 2 * H + skin)


def within_2h(pairs, x, y):
    """Row i's neighbours closer than 2h, from a pair list (its skin entries have W = 0)."""
    return [set(pairs.nbr[pairs.ptr[i]:pairs.ptr[i + 1]][pairs.w[pairs.ptr[i]:pairs.ptr[i + 1]] > 0])
            for i in range(x.size)]


def test_pairs_match_brute_force():
    x, y = cloud()
    pairs = find_pairs(x, y, H, 0, grid())
    d2 = (x[:, None] - x[None, :]) ** 2 + (y[:, None] - y[None, :]) ** 2
    for i in range(x.size):
        expected = set(np.flatnonzero((d2[i] < 4 * H * H) & (np.arange(x.size) != i)))
        assert set(pairs.nbr[pairs.ptr[i]:pairs.ptr[i + 1]]) == expected
    # ∇_i W_ij points from j to i scaled by dW/dr < 0, so it is antiparallel to r_ij
    i = np.repeat(np.arange(x.size), np.diff(pairs.ptr))
    dot = (x[i] - x[pairs.nbr]) * pairs.gx + (y[i] - y[pairs.nbr]) * pairs.gy
    assert np.all(dot <= 0)


def test_reused_buffers_grow_and_give_a_fresh_search():
    """A search into buffers that a smaller search sized gives what a search into fresh arrays
    gives, pair for pair and term for term."""
    buffers = PairBuffers()
    find_pairs(*cloud(n=200), H, 0, grid(), buffers=buffers)
    x, y = cloud(seed=3, n=800)
    reused, fresh = find_pairs(x, y, H, 0, grid(), buffers=buffers), find_pairs(x, y, H, 0, grid())
    for name in ("ptr", "nbr", "w", "gx", "gy", "f"):
        assert np.array_equal(getattr(reused, name), getattr(fresh, name)), name


def test_skin_pairs_carry_zero_kernel_terms():
    """Pairs between 2h and 2h + skin are listed with W = ∇W = F = 0, so sums ignore them."""
    x, y = cloud()
    skin = 0.1 * H
    pairs = find_pairs(x, y, H, 0, grid(skin), skin=skin)
    i = np.repeat(np.arange(x.size), np.diff(pairs.ptr))
    r = np.hypot(x[i] - x[pairs.nbr], y[i] - y[pairs.nbr])
    outer = r >= 2 * H
    assert outer.any() and np.all(r < 2 * H + skin)
    for values in (pairs.w, pairs.gx, pairs.gy, pairs.f):
        assert np.all(values[outer] == 0.0) and np.all(values[~outer & (r < 1.99 * H)] != 0.0)
    assert within_2h(pairs, x, y) == within_2h(find_pairs(x, y, H, 0, grid()), x, y)


def test_refreshed_list_equals_a_new_search():
    """Moved by less than skin/2, a refreshed list holds every pair now closer than 2h, with the
    same kernel terms as a new search; moved further, it refuses."""
    x, y = cloud()
    skin = 0.1 * H
    pairs = find_pairs(x, y, H, 0, grid(skin), skin=skin)
    rng = np.random.default_rng(2)
    step = 0.49 * skin / np.sqrt(2)
    x1, y1 = x + rng.uniform(-step, step, x.size), y + rng.uniform(-step, step, y.size)
    assert refresh_pairs(pairs, x1, y1, H, 0)
    fresh = find_pairs(x1, y1, H, 0, grid())
    assert within_2h(pairs, x1, y1) == within_2h(fresh, x1, y1)
    for i in range(x.size):
        listed = dict(zip(pairs.nbr[pairs.ptr[i]:pairs.ptr[i + 1]], pairs.f[pairs.ptr[i]:pairs.ptr[i + 1]]))
        for k in range(fresh.ptr[i], fresh.ptr[i + 1]):
            assert listed[fresh.nbr[k]] == pytest.approx(fresh.f[k], rel=1e-12)
    x2 = x.copy()
    x2[0] += 0.6 * skin
    assert not refresh_pairs(pairs, x2, y, H, 0)


def test_cells_narrower_than_the_search_radius_are_refused():
    x, y = cloud()
    with pytest.raises(ValueError, match="narrower"):
        find_pairs(x, y, H, 0, grid(), skin=0.1 * H)


def test_refresh_measures_the_movement_from_the_search():
    """Two moves of 0.3 skin each: the second refresh is refused (0.6 skin from the search)."""
    x, y = cloud()
    skin = 0.1 * H
    pairs = find_pairs(x, y, H, 0, grid(skin), skin=skin)
    assert refresh_pairs(pairs, x + 0.3 * skin, y, H, 0)
    assert not refresh_pairs(pairs, x + 0.6 * skin, y, H, 0)


def test_the_grid_grows_upwards_to_water_thrown_above_it_with_its_cells_numbered_as_before():
    """A particle above the grid's top (water thrown over the tank's walls): the list's grid gains
    rows above, and its pairs are a search's over a grid that reached that high from the start,
    pair for pair and term for term (the cells below are numbered as before)."""
    x, y = cloud()
    x[0], y[0], x[1], y[1] = 0.15, 0.6, 0.155, 0.6  # two drops 0.4 m over the grid's top
    near = NeighbourList(H, 0, grid(), 0.0, x.size)
    pairs = near.update(x, y)
    tall = find_pairs(x, y, H, 0, Grid.covering(-0.01, -0.01, 0.31, 0.7, 2 * H))
    assert near.grid.ny > grid().ny and near.grid.y0 + near.grid.ny * near.grid.side > 0.6
    assert (near.grid.x0, near.grid.y0, near.grid.side, near.grid.nx) == (grid().x0, grid().y0, grid().side, grid().nx)
    for name in ("ptr", "nbr", "w", "gx", "gy", "f"):
        assert np.array_equal(getattr(pairs, name), getattr(tall, name)), name
    assert set(pairs.nbr[pairs.ptr[0]:pairs.ptr[1]]) == {1}
    assert grid().reaching(0.2) == grid()  # no room needed: the grid as it was
