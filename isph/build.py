"""From a scene to a ready-to-step state: particles, masses (4), and the list of stages."""

from isph import porous
from isph.particles import build_particles
from isph.stepper import (RIGID_STAGES, Stepper, corrected_corrector, corrector, discretisation, make_state,
                           predictor, pressure_solve, wall_contact)


def stages_for(scene):
    """The stages a scene needs, in order; physics a scene does not declare is not in the list."""
    stages = [st for st in RIGID_STAGES if st is not wall_contact or scene.numerics.wall_contact]
    if scene.numerics.pressure_gradient == "corrected":
        stages[stages.index(corrector)] = corrected_corrector
    if not scene.porous:
        return stages

    def insert_after(stage, *new):
        k = stages.index(stage) + 1
        stages[k:k] = new

    stages.insert(0, porous.porous_media)
    insert_after(predictor, porous.porous_drag)
    if scene.interface.model == "paper":
        insert_after(porous.porous_drag, porous.interface_velocity)
        insert_after(pressure_solve, porous.interface_pressure)
    elif scene.interface.model == "averaged":
        insert_after(pressure_solve, porous.averaged_interface_pressure)
    return stages


def build(scene):
    """Particles and stepper for ``scene``."""
    h, kernel, _, _ = discretisation(scene)
    state = make_state(scene, build_particles(scene, h, kernel))
    if scene.porous:
        state.work.update(porous.porous_work(scene))
    return state, Stepper(state, stages_for(scene))
