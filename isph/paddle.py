"""A piston wavemaker: the tank's left wall (its wall row and dummy rows above the bed) moves as a
rigid paddle with a prescribed position X(t), and the fluid meets it where it is.

Goring (1978) moves the paddle with the water under a solitary wave, so that the wave it makes is
that wave: dX/dt = c η(ξ)/(d + η(ξ)), ξ = c(t − t_c) − (X − S/2), the stroke S = ∫η dx / d (the
wave's volume over the depth), the crest passing the paddle's mid-stroke at t_c = (r + S/2)/c, r
the distance from the crest at which η has fallen to 0.2 % of H, so that the motion starts at rest
to 0.2 % of H. Under Goring's wave, (25): η = H sech²(kξ), k = √(3H/(4d³)), c = √(g(d + H)),
S = 2H/(k d), r = 3.8/k (`motion = "goring"`). Under the Euler equations' own solitary wave of
height H (`isph.euler_wave`, `motion = "euler"`): its η and c, and its larger volume (8 % more at
H/d = 0.3), which the first-order wave lacks (the paddle page, where the height goes).
Or X(t) is read from a table (t, x) and interpolated linearly.
"""

from dataclasses import dataclass

import numpy as np

from isph.euler_wave import euler_celerity, euler_solitary_wave
from isph.particles import FLUID
from isph.scene import read_table
from isph.theory import solitary_celerity
from isph.walls import move_left_wall

GORING_STEP = 1e-4  # s: the RK4 step of the paddle's ODE (halving it moves the motion by 2e-14 of S)
START = 0.002  # of H: η where the motion starts and ends (sech²(3.8) for Goring's wave)


def goring_stroke(height, depth):
    """S = 2H/(k d) = √(16 H d/3)."""
    return np.sqrt(16.0 * height * depth / 3.0)


def euler_stroke(height, depth):
    """S = ∫η dx / d of the Euler wave of height H."""
    wave = euler_solitary_wave(height / depth)
    return float(np.trapezoid(wave.eta, wave.xs)) * depth


def goring_motion(height, depth, gravity):
    """(t, X) of Goring's solitary-wave paddle, under (25)."""
    k, c = np.sqrt(3.0 * height / (4.0 * depth**3)), solitary_celerity(height, depth, gravity)
    stroke = goring_stroke(height, depth)
    return piston_motion(lambda xi: height / np.cosh(k * xi) ** 2, c, depth, stroke, (3.8 + k * stroke / 2.0) / (k * c))


def euler_motion(height, depth, gravity):
    """(t, X) of the same paddle under the Euler equations' solitary wave of height H."""
    wave = euler_solitary_wave(height / depth)
    crest = int(np.argmax(wave.eta))
    reach = float(wave.xs[crest + np.argmax(wave.eta[crest:] < START * wave.eta[crest])] - wave.xs[crest]) * depth
    c, stroke = euler_celerity(height, depth, gravity), euler_stroke(height, depth)
    return piston_motion(lambda xi: depth * wave.elevation(xi / depth), c, depth, stroke, (reach + stroke / 2.0) / c)


def piston_motion(elevation, c, depth, stroke, t_crest):
    """(t, X) from rest to the end of the stroke, by RK4, of the paddle that moves with the water
    under the wave η = elevation(ξ), its crest passing mid-stroke at t_crest (module docstring)."""

    def speed(t, x):
        eta = elevation(c * (t - t_crest) - (x - stroke / 2.0))
        return c * eta / (depth + eta)

    steps = int(np.ceil(2.0 * t_crest / GORING_STEP))
    t = np.arange(steps + 1) * GORING_STEP
    x = np.zeros(steps + 1)
    for n in range(steps):
        tn, xn, dt = t[n], x[n], GORING_STEP
        k1 = speed(tn, xn)
        k2 = speed(tn + dt / 2, xn + dt / 2 * k1)
        k3 = speed(tn + dt / 2, xn + dt / 2 * k2)
        k4 = speed(tn + dt, xn + dt * k3)
        x[n + 1] = xn + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return t, x


WAVES = {"goring": (goring_motion, goring_stroke), "euler": (euler_motion, euler_stroke)}  # motion: its
# (t, X) and its stroke, from H, d (and g); the paddle of any of them makes a wave of height H


def paddle_motion(scene):
    """The (t, X) table of the scene's paddle."""
    p = scene.paddle
    if p.motion in WAVES:
        return WAVES[p.motion][0](p.height, p.depth or scene.water.level, scene.water.gravity)
    t, x = read_table(p.file).T  # a CSV of t_s, x_m
    return t, x


def paddle_stroke(scene):
    """The stroke of the scene's paddle: its wave's, or the table's farthest x."""
    p = scene.paddle
    if p.motion in WAVES:
        return WAVES[p.motion][1](p.height, p.depth or scene.water.level)
    return float(np.max(read_table(p.file)[:, 1]))


@dataclass
class Paddle:
    """The paddle's particles (indices), their x at X = 0, its motion table, and where it is; the
    water's push on it is the left wall's (`isph.loads`)."""

    index: np.ndarray
    x_rest: np.ndarray
    times: np.ndarray
    positions: np.ndarray
    x: float = 0.0  # X(t) now

    @classmethod
    def of(cls, scene, particles):
        """The wall and dummy particles left of the tank (x < 0) and above the bed (y > 0)."""
        P = particles
        index = np.flatnonzero((P.kind != FLUID) & (P.x < 0.0) & (P.y > 0.0))
        t, x = paddle_motion(scene)
        return cls(index=index, x_rest=P.x[index].copy(), times=t, positions=x)

    def position(self, t):
        """X(t): the table's, held at its ends."""
        return float(np.interp(t, self.times, self.positions))


def move_paddle(s):
    """The paddle at X(t + Δt) in the predicted and the current positions, moving at the step's
    mean speed (X(t + Δt) − X(t))/Δt, which the viscous term and the divergence of u* (11) see; the
    tank's left wall goes with it (`isph.walls.move_left_wall`)."""
    paddle, P = s.paddle, s.particles
    new = paddle.position(s.t + s.dt)
    speed = (new - paddle.x) / s.dt
    paddle.x = new
    i = paddle.index
    P.x[i] = s.xs[i] = paddle.x_rest + new
    P.u[i] = s.us[i] = speed
    if s.walls:
        move_left_wall(s.walls, new)
