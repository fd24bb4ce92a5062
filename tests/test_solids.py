"""Solids of any shape (isph.scene.Solid, isph.particles): a rectangle, a closed polygon or a bed
profile, each laid as a row of wall particles and two of dummies along its faces; the run-up on
its sloping faces (isph.runup)."""

import numpy as np
import pytest
from scipy.spatial import cKDTree

from isph.build import build
from isph.kernels import KERNELS, kernel_value
from isph.operators import density
from isph.particles import DUMMY, FLUID, WALL, build_particles, lattice_mass
from isph.runup import runup, sloping_faces
from isph.scene import SceneError, load_scene, parse_scene

DR = 0.01
TANK = {"tank": {"length": 1.0, "height": 0.3}, "water": {"level": 0.1}, "numerics": {"dr": DR, "t_end": 0.1}}
BEACH = [[0.3, 0.0], [0.9, 0.15], [1.0, 0.15]]  # a 1:4 slope from its toe at x = 0.3 m, then flat


def particles(solids):
    scene = parse_scene({**TANK, "solids": solids})
    return scene, build_particles(scene, scene.numerics.h, KERNELS[scene.numerics.kernel])


def test_a_rectangle_given_as_a_polygon_of_four_corners_lays_the_same_particles_bit_for_bit(scenes):
    rectangle = load_scene(scenes / "dam_break_obstacle.toml")
    b = rectangle.solids[0]
    polygon = load_scene(scenes / "dam_break_obstacle.toml", [
        f"solids.polygon=[[{b.x0}, {b.y0}], [{b.x1}, {b.y0}], [{b.x1}, {b.y1}], [{b.x0}, {b.y1}], [{b.x0}, {b.y0}]]",
        "solids.x0=0", "solids.x1=0", "solids.y0=0", "solids.y1=0"])
    h, kernel = rectangle.numerics.h, KERNELS[rectangle.numerics.kernel]
    P, Q = build_particles(rectangle, h, kernel), build_particles(polygon, h, kernel)
    for field in ("x", "y", "kind", "parent", "u", "v", "p"):
        assert np.array_equal(getattr(P, field), getattr(Q, field)), field


def test_a_sloping_bed_has_its_rows_parallel_to_the_face_dr_apart():
    """Away from the face's ends, each row k stands (k + ½) dr behind the slope, its points one
    spacing apart along it to within a fraction 1/(2n) of dr (n the face's length in spacings)."""
    scene, P = particles([{"bed": BEACH}])
    a, b = np.array(BEACH[0]), np.array(BEACH[1])
    along = (np.column_stack([P.x, P.y]) - a) @ (b - a) / np.hypot(*(b - a))
    length = np.hypot(*(b - a))
    behind = ((np.column_stack([P.x, P.y]) - a) @ np.array([b[1] - a[1], a[0] - b[0]])) / length  # > 0 in the bed
    middle = (along > 3 * DR) & (along < length - 3 * DR) & (behind > 0) & (behind < 3 * DR)
    for row, kinds in ((0, (WALL,)), (1, (DUMMY,)), (2, (DUMMY,))):
        on_row = middle & (np.abs(behind - (row + 0.5) * DR) < 0.25 * DR)
        assert on_row.any() and np.all(np.isin(P.kind[on_row], kinds))
        assert np.allclose(behind[on_row], (row + 0.5) * DR, atol=1e-9)
        gaps = np.diff(np.sort(along[on_row]))
        assert np.all(np.abs(gaps - DR) <= DR / (2 * round(length / DR)) + 1e-12)
    assert not np.any(middle & ~np.isin(P.kind, (WALL, DUMMY)))  # no fluid in the bed


def test_no_two_particles_closer_than_half_a_spacing_and_no_water_inside_a_solid():
    """Where two faces' rows meet (the toe, the corners of a triangle) points merge, not pile up."""
    triangle = [[0.1, 0.03], [0.2, 0.03], [0.15, 0.07], [0.1, 0.03]]
    scene, P = particles([{"bed": BEACH}, {"polygon": triangle}])
    nearest, _ = cKDTree(np.column_stack([P.x, P.y])).query(np.column_stack([P.x, P.y]), k=2)
    assert nearest[:, 1].min() >= 0.5 * DR
    fluid = P.kind == FLUID
    for solid in scene.solids:
        assert not np.any(solid.contains(P.x[fluid], P.y[fluid]))
    dummies = np.flatnonzero(P.kind == DUMMY)
    assert np.all(P.kind[P.parent[dummies]] == WALL)
    assert np.max(np.hypot(P.x[dummies] - P.x[P.parent[dummies]], P.y[dummies] - P.y[P.parent[dummies]])) < 3 * DR


@pytest.mark.parametrize("run", [4.0, 19.85])  # the tests' 1:4 slope and the run-up case's beach
def test_each_boundary_particle_weighs_its_share_of_its_row(run):
    """Where the rows of the bed and a slope meet at its toe, the merged points stand about 1.25 dr
    apart. Each boundary particle weighs its share of its row (`particles._row_share`), so the wall
    there is about as dense as elsewhere: no fluid particle within 3 dr of the toe of still water
    has ρ* under the free-surface threshold β ρ0 of (20) (lowest 0.987 ρ0 on 1:4, 0.993 on 1:19.85;
    weighed as dr each, 0.943 and 0.953, and still water over the toe moved at 25 mm/s, README).
    Rows on the lattice's cells weigh the lattice's mass, bit for bit."""
    scene, _ = particles([{"bed": [[0.3, 0.0], [1.0, 0.7 / run]]}])
    state, _ = build(scene)
    P, nf, nr = state.particles, state.n_fluid, state.n_rows
    state.neighbours.update(P.x, P.y)
    pairs = state.neighbours.pairs
    rho = np.empty(nr)
    density(nr, P.m, kernel_value(state.kernel, 0.0, state.h), pairs.ptr, pairs.nbr, pairs.w, rho)
    toe = np.hypot(P.x[:nf] - 0.3, P.y[:nf]) < 3 * DR
    assert toe.sum() >= 4
    assert rho[:nf][toe].min() >= scene.numerics.beta * scene.water.density
    flat, Q = particles([])
    m0 = lattice_mass(flat.water.density, DR, flat.numerics.h, KERNELS[flat.numerics.kernel])
    assert np.all(Q.m[Q.kind != FLUID] == m0)


@pytest.mark.parametrize("solid, words", [
    ({"polygon": [[0.2, 0.0], [0.5, 0.0], [0.5, 0.1]]}, "solids[0].polygon is open"),
    ({"polygon": [[0.2, 0.0], [0.5, 0.1], [0.5, 0.0], [0.2, 0.1], [0.2, 0.0]]}, "crosses itself"),
    ({"polygon": [[0.2, 0.0], [0.5, 0.0], [0.2, 0.0]]}, "corners: allowed 3 or more"),
    ({"polygon": [[0.9, 0.0], [1.2, 0.0], [1.2, 0.1], [0.9, 0.0]]}, "solids[0].polygon"),  # outside the tank
    ({"bed": [[0.0, 0.0], [0.5, 0.0], [0.4, 0.2]]}, "x increasing"),
    ({"bed": [[0.0, 0.0], [1.2, 0.1]]}, "out of range"),
    ({"bed": [[0.3]]}, "solids[0].bed: expected a list of points"),
    ({"bed": BEACH, "x0": 0.1}, "solids[0].x0: not used with solids[0].bed"),
    ({"bed": BEACH, "polygon": [[0.2, 0.0], [0.5, 0.0], [0.5, 0.1], [0.2, 0.0]]}, "not used with"),
])
def test_a_bad_solid_is_rejected_in_one_line_naming_it(solid, words):
    with pytest.raises(SceneError) as err:
        parse_scene({**TANK, "solids": [solid]})
    assert words in str(err.value) and "\n" not in str(err.value)


def test_the_run_up_is_the_highest_fluid_particle_touching_a_sloping_face():
    scene = parse_scene({**TANK, "solids": [{"bed": BEACH}, {"x0": 0.1, "x1": 0.2, "y0": 0.0, "y1": 0.05}]})
    faces = sloping_faces(scene)
    assert len(faces[0]) == 1  # the slope; the rectangle has none
    assert sorted(map(tuple, (faces[0][0], faces[1][0]))) == [(0.3, 0.0), (0.9, 0.15)]
    bed = lambda x: (x - 0.3) / 4  # noqa: E731
    x = np.array([0.5, 0.7, 0.75, 0.15])
    y = np.array([bed(0.5) + 0.5 * DR, bed(0.7) + 1.4 * DR, bed(0.75) + 5 * DR, 0.29])
    touching = np.cos(np.arctan(0.25))  # the distance to the face is this much of the height above it
    assert y[1] - y[0] > 0 and 1.4 * touching < 1.5 and 5 * touching > 1.5
    assert runup(faces, x, y, DR, 0.1) == pytest.approx(y[1] + 0.5 * DR - 0.1)  # not the one off the face, nor the far one
    squeezed = np.array([1.0, 0.6, 1.0, 1.0])  # its column's stretch: the top of its cell is 0.3 DR up
    assert runup(faces, x, y, DR, 0.1, squeezed) == pytest.approx(y[1] + 0.3 * DR - 0.1)
    assert np.isnan(runup(sloping_faces(parse_scene(TANK)), x, y, DR, 0.1))
