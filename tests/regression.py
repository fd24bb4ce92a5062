"""The stored regression benchmark: for every scene in data/scenes, and for the main switches, the
particle fields and each step's PPE iterations after `STEPS` steps at twice the scene's spacing,
with BLAS on one thread (its thread count changes the bits: README, Known limits).
`tests/test_regression.py` compares a fresh computation with the stored one.

After a deliberate change of the numerics, refresh it, and say in the commit why the numbers moved:

    python tests/regression.py
"""

import sys
from pathlib import Path

import numpy as np
from llvmlite import binding
from threadpoolctl import threadpool_info, threadpool_limits

from isph.build import build
from isph.run import speed_max, time_step
from isph.scene import SceneError, load_scene

ROOT = Path(__file__).resolve().parent.parent
SCENES = ROOT / "data" / "scenes"
STORE = Path(__file__).resolve().parent / "regression"
STEPS = 50
FIELDS = ("x", "y", "u", "v", "p", "rho")
SWITCHES = {  # name: (scene, overrides): the choices whose stages the scenes alone do not cover
    "solitary_rigid__symmetric": ("solitary_rigid", ["numerics.pressure_gradient=symmetric"]),
    "solitary_rigid__cg": ("solitary_rigid", ["numerics.solver=cg"]),
    "solitary_porous__averaged": ("solitary_porous", ["interface.model=averaged"]),
    "solitary_rigid__no_shifting": ("solitary_rigid", ["numerics.shifting=false"]),
    "solitary_rigid__walls_at_rest": ("solitary_rigid", ["numerics.wall_velocity=own"]),
}


def cases():
    """Name: (scene file, overrides), the scenes first."""
    out = {path.stem: (path, []) for path in sorted(SCENES.glob("*.toml"))}
    out.update({name: (SCENES / f"{scene}.toml", sets) for name, (scene, sets) in SWITCHES.items()})
    return out


def coarse_scene(path, sets):
    """The scene at twice its spacing, or at its own where twice does not fit its lattice."""
    dr = load_scene(path, sets).numerics.dr
    try:
        return load_scene(path, [*sets, f"numerics.dr={2 * dr}"])
    except SceneError:
        return load_scene(path, sets)


def machine():
    """The OpenBLAS kernels in use and the processor that Numba compiles for (e.g. 'Haswell on
    znver3'): either may round otherwise (the kernels' and the compiled loops' vector widths set
    the order of their sums)."""
    blas = ",".join(sorted({i.get("architecture", "?") for i in threadpool_info() if i["user_api"] == "blas"}))
    return f"{blas} on {binding.get_host_cpu_name()}"


def compute(path, sets):
    """Fields after STEPS steps (the run's own time step, (21)) and the iterations of each step."""
    scene = coarse_scene(path, sets)
    with threadpool_limits(1, user_api="blas"):
        state, stepper = build(scene)
        iterations = []
        for _ in range(STEPS):
            stepper.step(time_step(scene, speed_max(state)))
            iterations.append(state.pressure.report.iterations)
    P = state.particles
    return {**{name: getattr(P, name).copy() for name in FIELDS}, "ppe_iterations": np.array(iterations),
            "dr": np.float64(scene.numerics.dr), "tolerance": np.float64(scene.numerics.tolerance)}


def write():
    STORE.mkdir(exist_ok=True)
    for stale in STORE.glob("*.npz"):
        stale.unlink()
    for name, (path, sets) in cases().items():
        data = compute(path, sets)
        np.savez_compressed(STORE / f"{name}.npz", machine=np.str_(machine()), **data)
        print(f"{name}: {data['x'].size} particles at dr = {data['dr']:g} m, PPE iterations "
              f"{data['ppe_iterations'].sum()} over {STEPS} steps")


if __name__ == "__main__":
    sys.exit(write())
