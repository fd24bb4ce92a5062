"""What the builder makes of a scene: the ordered stages of its step, and only the state its
physics needs."""

import numpy as np
import pytest

from isph.build import build, stages_for
from isph.scene import load_scene

RIGID = ["predictor", "drift", "neighbours_predicted", "density_and_surface", "free_slip",
         "pressure_solve", "corrected_corrector", "wall_contact", "health_check"]
POROUS = ["porous_media", "predictor", "porous_drag", "interface_velocity", "drift",
          "neighbours_predicted", "density_and_surface", "free_slip", "pressure_solve", "interface_pressure",
          "corrected_corrector", "wall_contact", "health_check"]
NO_INTERFACE = [s for s in POROUS if s not in ("interface_velocity", "interface_pressure")]

COLLIDING = POROUS[:POROUS.index("corrected_corrector") + 1] + ["surface_collisions"] \
    + POROUS[POROUS.index("corrected_corrector") + 1:]  # a scene that asks for the surface's collisions
PORES = NO_INTERFACE[:NO_INTERFACE.index("neighbours_predicted") + 1] + ["pore_density"] \
    + NO_INTERFACE[NO_INTERFACE.index("neighbours_predicted") + 1:]


def with_shifting(stages):
    """A shifting scene's step: the shift after the corrector and the surface's collisions."""
    after = ("corrector", "corrected_corrector", "surface_collisions")
    j = 1 + max(k for k, name in enumerate(stages) if name in after)
    return stages[:j] + ["shifting"] + stages[j:]


STAGES = {  # (scene, overrides): the stage names of its step, in order
    ("solitary_rigid", ()): with_shifting(RIGID),  # the paper's scenes ask for shifting
    ("solitary_wall", ()): with_shifting(RIGID),  # the rigid case's numerics
    ("solitary_exact", ()): RIGID,
    ("solitary_rigid", ("numerics.shifting=false",)): RIGID,
    ("solitary_porous", ("numerics.shifting=false",)): POROUS,
    ("still_tank", ()): RIGID,
    ("dam_break", ()): RIGID,
    ("runup", ()): RIGID,
    ("still_beach", ()): RIGID,
    ("paddle_solitary", ()):  # the scene asks for shifting
        with_shifting(RIGID[:RIGID.index("drift") + 1] + ["move_paddle"] + RIGID[RIGID.index("drift") + 1:]),
    ("solitary_porous", ()): with_shifting(POROUS),
    ("dam_break_porous", ()): POROUS,
    ("dam_break_obstacle", ()): COLLIDING,
    ("dam_break_obstacle", ("numerics.surface_collisions=false",)): POROUS,
    ("darcy_column", ()): NO_INTERFACE,
    ("porous_dam_break", ()): PORES,
    ("porous_filling", ()): PORES,
    ("solitary_rigid", ("numerics.pressure_gradient=symmetric",)):
        with_shifting([s if s != "corrected_corrector" else "corrector" for s in RIGID]),
    ("solitary_rigid", ("numerics.wall_contact=false",)): with_shifting([s for s in RIGID if s != "wall_contact"]),
    ("solitary_rigid", ("numerics.wall_velocity=own",)): with_shifting([s for s in RIGID if s != "free_slip"]),
    ("solitary_porous", ("interface.model=none",)): with_shifting(NO_INTERFACE),
    ("solitary_porous", ("interface.model=averaged",)):
        with_shifting(NO_INTERFACE[:NO_INTERFACE.index("pressure_solve") + 1] + ["averaged_interface_pressure"]
                      + NO_INTERFACE[NO_INTERFACE.index("pressure_solve") + 1:]),
}


def test_every_scene_file_is_pinned(scenes):
    assert {p.stem for p in scenes.glob("*.toml")} == {scene for scene, sets in STAGES if not sets}


@pytest.mark.parametrize("scene, sets", sorted(STAGES))
def test_stage_names_in_order(scenes, scene, sets):
    names = [stage.__name__ for stage in stages_for(load_scene(scenes / f"{scene}.toml", list(sets)))]
    assert names == STAGES[scene, sets]


def test_a_rigid_scene_has_no_porous_state_and_a_switched_off_stage_no_counter(scenes):
    state, _ = build(load_scene(scenes / "solitary_rigid.toml", ["numerics.dr=0.02", "numerics.wall_contact=false",
                                                                  "numerics.shifting=false"]))
    assert state.porous is None and state.walls is None and state.shifting is None
    state, _ = build(load_scene(scenes / "solitary_porous.toml", ["numerics.dr=0.02"]))
    assert state.porous.nu == pytest.approx(1e-6) and state.walls.held == 0


@pytest.mark.parametrize("shifting", ["false", "true"])
def test_the_predictor_reads_the_last_steps_pairs(scenes, shifting):
    """The predictor's viscous term reads the pairs of the last step's r* (`isph.stepper.predictor`),
    which lag r_t by O(Δt²) and, in a scene that shifts, by the step's shift; over pairs found afresh
    at r_t it differs by less than the pressure solve's own resolution, its relative tolerance times
    g (measured: 6e-8 g after 20 steps without shifting, 1.1e-7 g with it)."""
    from isph import operators
    from isph.neighbours import find_pairs

    sc = load_scene(scenes / "solitary_rigid.toml", ["numerics.dr=0.02", f"numerics.shifting={shifting}"])
    state, stepper = build(sc)
    assert state.neighbours.pairs is not None  # the first step's, at r_0
    for _ in range(20):
        stepper.step(sc.numerics.dt)
    P, nf = state.particles, state.n_fluid

    def viscous(pairs):
        ax, ay = np.zeros(P.n), np.zeros(P.n)
        operators.viscous_acceleration(nf, P.m, P.rho, P.u, P.v, sc.water.viscosity, pairs.ptr, pairs.nbr,
                                       pairs.f, ax, ay)
        return ax[:nf], ay[:nf]

    ax, ay = viscous(state.neighbours.pairs)
    fx, fy = viscous(find_pairs(P.x, P.y, state.h, state.kernel, state.neighbours.grid, state.n_rows))
    assert np.hypot(fx, fy).max() > 0.0
    assert np.max(np.hypot(ax - fx, ay - fy)) <= sc.numerics.tolerance * sc.water.gravity


def test_the_health_check_names_the_first_non_finite_and_the_fastest_particle(scenes):
    """`isph.health.health_check`: a NaN pressure is named by its particle before any speed, and of
    the particles above the speed bound the fastest is named, with its speed."""
    from isph.health import Unstable, health_check

    state, _ = build(load_scene(scenes / "solitary_rigid.toml", ["numerics.dr=0.02", "numerics.max_speed=1.0"]))
    P = state.particles
    health_check(state)  # the wave at t = 0 is under 1 m/s
    P.u[[5, 9]] = [2.0, 3.0]
    with pytest.raises(Unstable, match=r"particle 9 at .* moves at 3 m/s, above the bound 1 m/s"):
        health_check(state)
    P.p[7] = np.nan
    with pytest.raises(Unstable, match=r"particle 7 at .* non-finite velocity or pressure"):
        health_check(state)
