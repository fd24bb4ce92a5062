"""The piston wavemaker (isph.paddle): Goring's motion under (25) and under the Euler wave, the
paddle's particles following it, and its bad input."""

from pathlib import Path

import numpy as np
import pytest

from isph.build import build
from isph.loads import wall_pushes
from isph.euler_wave import euler_celerity, euler_elevation
from isph.paddle import euler_motion, euler_stroke, goring_motion, goring_stroke
from isph.run import speed_max, time_step
from isph.scene import SceneError, load_scene
from isph.theory import solitary_celerity

SCENE = Path(__file__).resolve().parent.parent / "data" / "scenes" / "paddle_solitary.toml"
H, D, G = 0.06, 0.2, 9.8


@pytest.mark.parametrize("motion, stroke_of, celerity", [(goring_motion, goring_stroke, solitary_celerity),
                                                      (euler_motion, euler_stroke, euler_celerity)])
def test_motion_covers_the_stroke_and_moves_with_the_crest(motion, stroke_of, celerity):
    """Under (25) and under the Euler wave: the motion starts at rest and ends at the stroke, to
    0.2 % of S (the wave's tail beyond where η is 0.2 % of H); at mid-stroke the paddle moves with
    the water under the crest, c H/(d + H) with the wave's own c, to the RK4 step's 1e-3 (the speed
    is a finite difference of the table)."""
    t, x = motion(H, D, G)
    stroke = stroke_of(H, D)
    assert x[0] == 0.0 and np.all(np.diff(x) >= 0)
    assert x[-1] == pytest.approx(stroke, rel=2e-3)
    mid = np.searchsorted(x, stroke / 2)
    speed = (x[mid + 1] - x[mid - 1]) / (t[mid + 1] - t[mid - 1])
    assert speed == pytest.approx(celerity(H, D, G) * H / (D + H), rel=1e-3)


def test_euler_stroke_is_the_waves_volume():
    """The Euler paddle's stroke is its wave's volume over d: the trapezoid sum of the wave's own
    surface against a fine sum of `euler_elevation`, to 1e-6; 8 % longer than Goring's S = 2H/(kd)
    at H/d = 0.3, (25)'s volume being first-order."""
    x_fine = np.linspace(-8.0, 8.0, 800001)  # 40 d each side, where η is 3e-14 of H
    volume = np.trapezoid(euler_elevation(x_fine, 0.0, H, D, 0.0, G), x_fine)
    assert euler_stroke(H, D) == pytest.approx(volume / D, rel=1e-6)
    assert euler_stroke(H, D) / goring_stroke(H, D) == pytest.approx(1.084, abs=0.005)


def test_paddle_particles_follow_the_motion_and_hold_the_water_back():
    """After 40 steps the paddle's wall and dummy rows sit at their rest x plus X(t), move at the
    step's mean speed, and every fluid particle is in front of the paddle's face."""
    scene = load_scene(SCENE, ["numerics.dr=0.02"])
    state, stepper = build(scene)
    for _ in range(40):
        stepper.step(time_step(scene, speed_max(state)))
    paddle, P = state.paddle, state.particles
    X = paddle.position(state.t)
    assert X > 0 and paddle.x == X
    assert np.allclose(P.x[paddle.index], paddle.x_rest + X)
    previous = paddle.position(state.t - scene.numerics.dt)
    assert np.allclose(P.u[paddle.index], (X - previous) / scene.numerics.dt)
    assert np.all(P.x[:state.n_fluid] > X)


AT_REST = 1e-3  # of the stroke: the paddle has barely moved (t ≤ 0.16 s); the push its speed makes,
# ρ0 c dX/dt d, is under 0.6 N/m, 0.3 % of the still water's
START = 0.02  # s: the start's pressure transient (the first solve gives the top rows a fraction of
# their weight, as in the still tank: README, Known limits) is over by then


def test_the_water_pushes_the_paddle_at_rest_with_its_weight():
    """While the paddle has barely moved the water pushes it with ρ0 g d²/2, within 2 % (the still
    tank's bed-pressure bar, issue 15) once the start's transient is over; its waterline particle,
    free surface, counts as dry (ρ0 g dr²/2, 1 % of the push at dr = 0.02 m). With the dry wall
    particles above the water at the surface's pressure, as the push read before isph.loads, it
    was 12 % over. NaN before the first step, whose solve gives the wall particles a pressure."""
    scene = load_scene(SCENE, ["numerics.dr=0.02"])
    state, stepper = build(scene)
    assert np.all(np.isnan(wall_pushes(state)))
    stroke, still = euler_stroke(H, D), 0.5 * scene.water.density * scene.water.gravity * D ** 2
    pushes = []
    while state.paddle.x < AT_REST * stroke:
        stepper.step(scene.numerics.dt)
        if state.t >= START:
            pushes.append(wall_pushes(state)[0])  # the left wall: the paddle
    assert len(pushes) > 100 and np.all(np.abs(np.array(pushes) / still - 1.0) < 0.02)


@pytest.mark.parametrize("overrides, key", [
    (["paddle.height=0.2"], "paddle.height / depth"),  # H/d = 1 > the solitary limit
    (["paddle.height=0"], "paddle.height"),
    (["paddle.motion='euler'", "paddle.height=0.2"], "paddle.height / depth"),
    (["paddle.motion='flap'"], "paddle.motion"),
    (["paddle.motion='table'"], "paddle.file"),  # no file
])
def test_bad_paddle(overrides, key):
    with pytest.raises(SceneError, match=key.replace(".", r"\.")):
        load_scene(SCENE, overrides)


def test_paddle_stroke_longer_than_the_tank(tmp_path):
    table = tmp_path / "stroke.csv"
    table.write_text("t_s,x_m\n0,0\n1,2.5\n")
    with pytest.raises(SceneError, match="paddle stroke = 2.5 m is out of range: allowed < tank.length = 2.0"):
        load_scene(SCENE, ["tank.length=2.0", "paddle.motion='table'", f"paddle.file='{table}'"])
    assert load_scene(SCENE, ["paddle.motion='table'", f"paddle.file='{table}'"]).paddle.motion == "table"
