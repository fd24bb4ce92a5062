"""From a scene to a ready-to-step state: the discretisation, the particles with their mass (4),
the typed state each stage shares, and the list of stages the scene's physics needs."""

import numpy as np

from isph import paddle, porous, shifting, stepper, walls
from isph.health import Health, health_check
from isph.kernels import KERNELS
from isph.loads import Loads
from isph.neighbours import Grid, NeighbourList
from isph.particles import DUMMY, FLUID, build_particles, wall_normals
from isph.pressure import PressureSolver
from isph.state import State

SKIN = 0.2  # Verlet skin / h: a search every few steps (README, Speed)


def stages_for(scene):
    """The stages of one step, in order, each with the scene condition that includes it."""
    numerics, has_porous, interface = scene.numerics, bool(scene.porous), scene.interface.model
    pores = any(b.holds_water for b in scene.porous)
    corrected = numerics.pressure_gradient == "corrected"
    plan = [
        (porous.porous_media, has_porous),
        (stepper.predictor, True),
        (porous.porous_drag, has_porous),
        (porous.interface_velocity, has_porous and interface == "paper"),
        (stepper.drift, True),
        (paddle.move_paddle, scene.paddle.motion != "none"),
        (stepper.neighbours_predicted, True),
        (porous.pore_density, pores),
        (stepper.density_and_surface, True),
        (walls.free_slip, numerics.wall_velocity == "slip"),
        (stepper.pressure_solve, True),
        (porous.interface_pressure, has_porous and interface == "paper"),
        (porous.averaged_interface_pressure, has_porous and interface == "averaged"),
        (stepper.corrector, not corrected),
        (stepper.corrected_corrector, corrected),
        (stepper.surface_collisions, numerics.surface_collisions),
        (shifting.shifting, numerics.shifting),
        (walls.wall_contact, numerics.wall_contact),
        (health_check, True),
    ]
    return [stage for stage, included in plan if included]


def surface_pressure(scene):
    """Pressure on the free-surface particles: 0, as in the paper, for the symmetric gradient,
    which pushes the surface particles out under any constant pressure; ρ0 g dr/2 for the
    corrected gradient, which sees only pressure differences, so that p = 0 falls half a spacing
    above the surface particles' centres, on the free surface itself (where `isph.surface` puts
    it), and the bed pressure of still water is ρ0 g d, not ρ0 g (d − dr/2)."""
    if scene.numerics.pressure_gradient == "symmetric":
        return 0.0
    return 0.5 * scene.water.density * scene.water.gravity * scene.numerics.dr


def build(scene):
    """The state and the stepper of ``scene``, at t = 0."""
    numerics, tank = scene.numerics, scene.tank
    h, kernel, dr = numerics.h, KERNELS[numerics.kernel], numerics.dr
    P = build_particles(scene, h, kernel)
    n_fluid = int(np.count_nonzero(P.kind == FLUID))
    n_rows = int(np.count_nonzero(P.kind != DUMMY))
    skin = SKIN * h
    grid = Grid.covering(-4 * dr, -4 * dr, tank.length + 4 * dr, tank.height + 4 * dr, 2 * h + skin)
    max_speed = numerics.max_speed or 10.0 * np.sqrt(scene.water.gravity * tank.height)
    state = State(
        scene=scene, particles=P, n_fluid=n_fluid, n_rows=n_rows, h=h, kernel=kernel,
        neighbours=NeighbourList(h, kernel, grid, skin, n_rows),
        pressure=PressureSolver(numerics.solver, numerics.tolerance, numerics.max_iterations),
        surface_pressure=surface_pressure(scene), health=Health(max_speed, numerics.max_volume_change),
        xs=P.x.copy(), ys=P.y.copy(), us=P.u.copy(), vs=P.v.copy(), ax=np.zeros(P.n), ay=np.zeros(P.n),
        surface=np.zeros(P.n, bool), rest_density=np.full(P.n, scene.water.density),
        expansion=np.zeros(P.n), div_r_own=np.zeros(n_rows), div_r_rest=np.zeros(n_rows),
        wet=np.ones(P.n, bool), walls=walls.WallContact.of(scene) if numerics.wall_contact else None,
        free_slip=walls.FreeSlip(*wall_normals(scene, P.x[n_fluid:n_rows], P.y[n_fluid:n_rows]).T)
        if numerics.wall_velocity == "slip" else None,
        porous=porous.PorousBed.of(scene, h, kernel) if scene.porous else None,
        shifting=shifting.Shifting.of(n_fluid) if numerics.shifting else None,
        paddle=paddle.Paddle.of(scene, P) if scene.paddle.motion != "none" else None,
        loads=Loads.of(scene, P))
    if state.porous and state.porous.pores:  # the walls' rest density for good, the fluid's at t = 0
        state.porous.pores.rest_density(n_rows, P.x, P.y, scene.water.density, state.rest_density)
        P.rho[:] = state.rest_density
    state.neighbours.update(P.x, P.y)  # the first predictor's pairs (`stepper.predictor`)
    return state, stepper.Stepper(state, stages_for(scene))
