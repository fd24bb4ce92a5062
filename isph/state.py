"""What one step shares between its stages: a `State` of typed fields, each owned by the module
whose physics it is. `isph.build` makes it from a scene; the stages (`isph.stepper`,
`isph.porous`, `isph.walls`, `isph.shifting`, `isph.paddle`, `isph.health`) read and write it,
and the samples read the solids' and walls' loads from it (`isph.loads`); `isph.run` carries it from step
to step, and a checkpoint pickles it whole."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from isph.health import Health
    from isph.loads import Loads
    from isph.neighbours import NeighbourList
    from isph.paddle import Paddle
    from isph.particles import Particles
    from isph.porous import PorousBed
    from isph.pressure import PressureSolver
    from isph.scene import Scene
    from isph.shifting import Shifting
    from isph.walls import FreeSlip, WallContact


@dataclass
class State:
    """The particles, the scene, and what each stage keeps for the stages after it.

    Predicted fields (7) are written by the predictor and the drift; the free-surface flags (20)
    and the ∇·r* of the fluid by the density stage; the acceleration is the scratch of the
    predictor and the corrector. The optional parts are None when the scene leaves their physics
    out (isph.build)."""

    scene: Scene
    particles: Particles
    n_fluid: int  # fluid particles: rows 0..n_fluid-1 of every array
    n_rows: int  # fluid and wall particles: the unknowns of the PPE (11); the dummies follow
    h: float  # smoothing length
    kernel: int  # kernel id (isph.kernels)
    neighbours: NeighbourList
    pressure: PressureSolver  # with the report of its latest solve
    surface_pressure: float  # pressure held on the free-surface particles (isph.build.surface_pressure)
    health: Health
    xs: np.ndarray  # r*, u* of (6)-(7), all particles
    ys: np.ndarray
    us: np.ndarray  # a wall particle's: its own velocity, and in the pressure solve its slip (isph.walls.free_slip)
    vs: np.ndarray
    ax: np.ndarray  # acceleration: viscous in the predictor, pressure in the corrector
    ay: np.ndarray
    surface: np.ndarray  # free-surface flags (20), all particles (False for the dummies)
    rest_density: np.ndarray  # ρ0 of (5), (11), (20) per particle: the water's, or n̄ ρ0 (isph.porous.pore_density)
    expansion: np.ndarray  # −D ln ρ0_i/Dt over the step: the ∇·u the rest density asks for (0 in open water)
    div_r_own: np.ndarray  # ∇·r* of the fluid and wall particles with V_j = m_j/ρ_j (Lind et al. 2012)
    div_r_rest: np.ndarray  # ∇·r* of the fluid and wall particles with V_j = m_j/ρ0 (the interior test)
    wet: np.ndarray  # particles the corrected gradient sums over (isph.stepper.corrected_corrector)
    walls: WallContact | None = None
    free_slip: FreeSlip | None = None
    porous: PorousBed | None = None
    shifting: Shifting | None = None
    paddle: Paddle | None = None
    loads: Loads | None = None  # sampled only (isph.run), no stage reads it
    t: float = 0.0
    step: int = 0
    dt: float = 0.0
