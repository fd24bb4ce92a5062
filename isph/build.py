"""From a scene to a ready-to-step state: particles, masses (4), and the list of stages."""

from isph.particles import build_particles
from isph.stepper import RIGID_STAGES, Stepper, discretisation, make_state


def stages_for(scene):
    """The stages a scene needs, in order; physics a scene does not declare is not in the list."""
    return list(RIGID_STAGES)


def build(scene):
    """Particles and stepper for ``scene``."""
    h, kernel, _ = discretisation(scene)
    state = make_state(scene, build_particles(scene, h, kernel))
    return state, Stepper(state, stages_for(scene))
