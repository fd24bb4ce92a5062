"""Solids hold the water back (isph.walls): the holding stage on a block's faces and corners, and the
health check that names the solid a particle entered."""

import numpy as np
import pytest

from isph.build import build
from isph.health import Unstable, health_check
from isph.scene import parse_scene
from isph.particles import WALL, wall_normals
from isph.walls import free_slip, wall_contact

DR = 0.01
GAP = DR / 4


def tank_with_a_block():
    """A 0.6 m tank, 0.1 m of water, a block 0.2 ≤ x ≤ 0.3, 0 ≤ y ≤ 0.06 standing on the bed."""
    state, _ = build(parse_scene({"tank": {"length": 0.6, "height": 0.3}, "water": {"level": 0.1},
                                  "solids": [{"x0": 0.2, "x1": 0.3, "y0": 0.0, "y1": 0.06}],
                                  "numerics": {"dr": DR, "t_end": 0.1}}))
    return state


def place(state, points, velocities):
    """Put the first fluid particles at ``points`` with ``velocities``; return their indices."""
    P = state.particles
    k = np.arange(len(points))
    P.x[k], P.y[k] = np.array(points, float).T
    P.u[k], P.v[k] = np.array(velocities, float).T
    return k


@pytest.mark.parametrize("point, velocity, held_at, held_velocity", [
    ((0.2005, 0.03), (1.0, 0.3), (0.2 - GAP, 0.03), (0.0, 0.3)),   # just inside the left face
    ((0.2995, 0.03), (-1.0, 0.0), (0.3 + GAP, 0.03), (0.0, 0.0)),  # just inside the right face
    ((0.25, 0.0595), (0.2, -0.5), (0.25, 0.06 + GAP), (0.2, 0.0)),  # just inside the top
    ((0.2001, 0.0599), (0.5, -0.5), (0.2 - GAP, 0.0599), (0.0, -0.5)),  # the top-left corner
    ((0.21, 0.001), (0.1, -0.1), (0.2 - GAP, GAP), (0.0, 0.0)),  # on the bed: out sideways, not down
    ((0.25, 0.06 + 0.5 * GAP), (0.0, 0.2), (0.25, 0.06 + GAP), (0.0, 0.2)),  # in the gap, moving away
])
def test_a_particle_at_a_block_is_held_outside_its_nearest_open_face(point, velocity, held_at, held_velocity):
    state = tank_with_a_block()
    (i,) = place(state, [point], [velocity])
    wall_contact(state)
    P = state.particles
    assert (P.x[i], P.y[i]) == pytest.approx(held_at, abs=1e-12)
    assert (P.u[i], P.v[i]) == pytest.approx(held_velocity, abs=1e-12)
    assert state.walls.held >= 1


def test_a_particle_clear_of_every_solid_is_left_alone_and_the_tank_walls_still_hold():
    state = tank_with_a_block()
    k = place(state, [(0.1, 0.05), (0.001, 0.05), (0.5999, 0.001)], [(0.1, 0.1), (-0.2, 0.0), (0.3, -0.2)])
    wall_contact(state)
    P = state.particles
    assert (P.x[k[0]], P.y[k[0]], P.u[k[0]], P.v[k[0]]) == (0.1, 0.05, 0.1, 0.1)
    assert (P.x[k[1]], P.u[k[1]]) == (GAP, 0.0)
    assert (P.x[k[2]], P.y[k[2]], P.u[k[2]], P.v[k[2]]) == pytest.approx((0.6 - GAP, GAP, 0.0, 0.0))
    assert state.walls.held == 2


def test_the_health_check_names_the_solid_a_particle_entered():
    state = tank_with_a_block()
    place(state, [(0.25, 0.03)], [(0.0, 0.0)])
    with pytest.raises(Unstable, match=r"particle 0 at \(0\.2500, 0\.0300\) m is inside solids\[0\]"):
        health_check(state)


def test_water_above_the_walls_passes_over_them_and_a_spill_over_a_wall_stops_the_run():
    """The tank has no lid: a particle above its walls' top (tank.height = 0.3 m) is not held by
    the side walls and is no failure while it is over the tank; past a wall it has spilled, and
    the run stops naming the wall; through a wall below its top, it has left the tank."""
    state = tank_with_a_block()
    k = place(state, [(0.5999, 0.35), (0.3, 0.9)], [(0.4, 1.0), (0.0, 2.0)])
    wall_contact(state)
    P = state.particles
    assert (P.x[k[0]], P.u[k[0]]) == (0.5999, 0.4) and state.walls.held == 0
    health_check(state)
    place(state, [(0.6001, 0.35)], [(0.4, 1.0)])
    with pytest.raises(Unstable, match=r"particle 0 spilled over the tank's right wall, above its top at "
                                       r"tank.height = 0.3 m \(position \(0\.6001, 0\.3500\) m\)"):
        health_check(state)
    place(state, [(-0.0001, 0.31)], [(-0.4, 1.0)])
    with pytest.raises(Unstable, match=r"particle 0 spilled over the tank's left wall"):
        health_check(state)
    place(state, [(0.6001, 0.2)], [(0.4, 0.0)])
    with pytest.raises(Unstable, match=r"particle 0 left the tank \(position \(0\.6001, 0\.2000\) m\)"):
        health_check(state)


def test_a_drop_thrown_over_the_walls_falls_back_and_the_run_goes_on():
    """A surface particle sent up at 2 m/s in a tank whose walls stand 0.05 m over the water rises
    0.2 m, 0.15 m over their top (v²/2g), out of the neighbour grid the tank's height sized, and
    falls back into the water: the grid grows to reach it, and nothing stops the run."""
    scene = parse_scene({"tank": {"length": 0.4, "height": 0.15}, "water": {"level": 0.1},
                         "numerics": {"dr": DR, "t_end": 1.0}})
    state, stepper = build(scene)
    P, nf = state.particles, state.n_fluid
    top = np.flatnonzero(np.abs(P.x[:nf] - 0.2) < DR)
    i = top[np.argmax(P.y[top])]
    P.v[i] = 2.0
    highest = []
    for _ in range(450):  # 0.45 s: up in 0.2 s, down to the water in 0.2 s more
        stepper.step(0.001)
        highest.append(P.y[i])
    assert max(highest) > scene.tank.height + 0.1
    assert state.neighbours.grid.y0 + state.neighbours.grid.ny * state.neighbours.grid.side > max(highest)
    assert P.y[i] < scene.water.level


def tank_with_a_beach_and_a_triangle():
    """The tank of `tank_with_a_block` with a 1:4 beach from x = 0.3 m and a triangle on the bed."""
    state, _ = build(parse_scene({"tank": {"length": 0.6, "height": 0.3}, "water": {"level": 0.1},
                                  "solids": [{"bed": [[0.3, 0.0], [0.6, 0.075]]},
                                             {"polygon": [[0.1, 0.0], [0.2, 0.0], [0.15, 0.04], [0.1, 0.0]]}],
                                  "numerics": {"dr": DR, "t_end": 0.1}}))
    return state


SLOPE_NORMAL = np.array([-0.25, 1.0]) / np.hypot(0.25, 1.0)  # out of the 1:4 beach, into the water


@pytest.mark.parametrize("depth", [0.001, -0.5 * GAP])  # inside the beach; in the gap above it
def test_a_particle_at_a_sloping_face_is_held_a_gap_off_it_along_its_normal(depth):
    state = tank_with_a_beach_and_a_triangle()
    foot = np.array([0.5, 0.05])  # on the face
    point, velocity = foot - depth * SLOPE_NORMAL, np.array([0.3, -0.4])
    (i,) = place(state, [point], [velocity])
    wall_contact(state)
    P = state.particles
    assert (P.x[i], P.y[i]) == pytest.approx(tuple(foot + GAP * SLOPE_NORMAL), abs=1e-12)
    into = min(velocity @ SLOPE_NORMAL, 0.0)
    assert (P.u[i], P.v[i]) == pytest.approx(tuple(velocity - into * SLOPE_NORMAL), abs=1e-12)
    assert P.u[i] * SLOPE_NORMAL[0] + P.v[i] * SLOPE_NORMAL[1] == pytest.approx(0.0, abs=1e-12)


def test_a_particle_near_a_polygons_corner_is_held_a_gap_from_the_corner():
    state = tank_with_a_beach_and_a_triangle()
    (i,) = place(state, [(0.15, 0.04 + 0.5 * GAP)], [(0.1, -0.3)])  # above the triangle's apex, moving down
    wall_contact(state)
    P = state.particles
    assert (P.x[i], P.y[i], P.u[i], P.v[i]) == pytest.approx((0.15, 0.04 + GAP, 0.1, 0.0), abs=1e-12)


def test_the_health_check_names_the_polygon_a_particle_entered():
    state = tank_with_a_beach_and_a_triangle()
    place(state, [(0.15, 0.01)], [(0.0, 0.0)])
    with pytest.raises(Unstable, match=r"is inside solids\[1\]"):
        health_check(state)


def test_each_wall_particle_has_the_normal_of_its_face_or_its_corner():
    """Along the bed and the slope the face's normal; at the tank's corner and a block's, the
    corner's bisector (the wall rows are mitred there)."""
    scene = parse_scene({"tank": {"length": 1.0, "height": 0.3}, "water": {"level": 0.1},
                         "solids": [{"bed": [[0.5, 0.0], [1.0, 0.05]]}, {"x0": 0.2, "x1": 0.3, "y0": 0.0, "y1": 0.06}],
                         "numerics": {"dr": DR, "t_end": 0.1}})
    P = build(scene)[0].particles
    walls = np.flatnonzero(P.kind == WALL)
    normals = wall_normals(scene, P.x[walls], P.y[walls])
    slope = np.arctan(0.05 / 0.5)
    r = 0.5 * np.sqrt(2.0)
    for point, normal in [((0.1, -0.005), (0.0, 1.0)), ((0.75, 0.025), (-np.sin(slope), np.cos(slope))),
                          ((-0.005, -0.005), (r, r)), ((0.195, 0.065), (-r, r)), ((0.25, 0.065), (0.0, 1.0))]:
        k = np.argmin(np.hypot(P.x[walls] - point[0], P.y[walls] - point[1]))
        assert normals[k] == pytest.approx(normal, abs=1e-9), point


def test_the_walls_slip_under_the_fluid_in_the_pressure_solve():
    """A wall particle takes its fluid neighbours' velocity along its face, none across it, and
    its dummies take the wall particle's: a uniform flow (u, v) gives (u, 0) to the bed, (0, v) to
    the side walls."""
    state = tank_with_a_block()
    P, nf, nr = state.particles, state.n_fluid, state.n_rows
    state.us[:nf], state.vs[:nf] = 0.3, -0.2
    free_slip(state)
    pairs = state.neighbours.pairs
    wet = np.zeros(P.n, bool)  # within a fluid particle's kernel support
    wet[pairs.nbr[:pairs.ptr[nf]][pairs.w[:pairs.ptr[nf]] > 0]] = True
    bed = np.flatnonzero(wet & (P.kind == WALL) & (P.y < 0) & (P.x > 0.02) & (P.x < 0.18))
    left = np.flatnonzero(wet & (P.kind == WALL) & (P.x < 0) & (P.y > 0.02))
    assert bed.size and left.size
    assert state.us[bed] == pytest.approx(0.3) and state.vs[bed] == pytest.approx(0.0, abs=1e-12)
    assert state.us[left] == pytest.approx(0.0, abs=1e-12) and state.vs[left] == pytest.approx(-0.2)
    dummies = np.arange(nr, P.n)
    assert np.array_equal(state.us[dummies], state.us[P.parent[dummies]])
    assert not np.any(state.us[~wet & (P.kind == WALL)])  # no fluid neighbour: the wall's own, at rest


def test_a_film_sliding_over_a_flat_bed_keeps_its_momentum():
    """Two rows of water, 0.5 m long, sliding at 0.6 m/s over the bed without viscosity: the bed
    pushes only upwards, so Σ m u holds. Tolerance 1 % of it over 0.5 s: the corrected gradient of
    (10) is not a pair force and conserves momentum only to its consistency error (0.15 % measured;
    with the walls at rest in the pressure solve the film lost 6 % by 0.5 s and 51 % by 1 s: README,
    the numerical method)."""
    scene = parse_scene({"tank": {"length": 2.0, "height": 0.3}, "water": {"level": 0.0, "viscosity": 0.0},
                         "water_blocks": [{"x0": 0.5, "x1": 1.0, "y0": 0.0, "y1": 2 * DR}],
                         "numerics": {"dr": DR, "dt": 0.001, "t_end": 0.5}})
    state, stepper = build(scene)
    P, nf = state.particles, state.n_fluid
    P.u[:nf] = 0.6
    momentum = np.sum(P.m[:nf] * P.u[:nf])
    for _ in range(500):
        stepper.step(0.001)
    assert np.sum(P.m[:nf] * P.u[:nf]) == pytest.approx(momentum, rel=0.01)
