"""A piston wavemaker: the tank's left wall (its wall row and dummy rows above the bed) moves as a
rigid paddle with a prescribed position X(t), and the fluid meets it where it is.

Goring (1978) moves the paddle with the water under a solitary wave (25), so that the wave it
makes is that wave: dX/dt = c η(X, t)/(d + η(X, t)), η = H sech²(k(c(t − t_c) − (X − S/2))),
k = √(3H/(4d³)), c = √(g(d + H)); the stroke is S = 2H/(k d), and the crest passes the paddle's
mid-stroke at t_c = (3.8 + k S/2)/(k c), which starts the motion at rest to 0.2 % of H.
Or X(t) is read from a table (t, x) and interpolated linearly.
"""

from dataclasses import dataclass

import numpy as np

from isph.particles import FLUID, WALL
from isph.scene import read_table
from isph.theory import solitary_celerity
from isph.walls import move_left_wall

GORING_STEP = 1e-4  # s: the RK4 step of the paddle's ODE (halving it moves the motion by 2e-14 of S)


def goring_stroke(height, depth):
    """S = 2H/(k d) = √(16 H d/3)."""
    return np.sqrt(16.0 * height * depth / 3.0)


def goring_motion(height, depth, gravity):
    """(t, X) of Goring's solitary-wave paddle from rest to the end of its stroke, by RK4."""
    k, c = np.sqrt(3.0 * height / (4.0 * depth**3)), solitary_celerity(height, depth, gravity)
    stroke = goring_stroke(height, depth)
    t_crest = (3.8 + k * stroke / 2.0) / (k * c)

    def speed(t, x):
        eta = height / np.cosh(k * (c * (t - t_crest) - (x - stroke / 2.0))) ** 2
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


def paddle_motion(scene):
    """The (t, X) table of the scene's paddle."""
    p = scene.paddle
    if p.motion == "goring":
        return goring_motion(p.height, p.depth or scene.water.level, scene.water.gravity)
    t, x = read_table(p.file).T  # a CSV of t_s, x_m
    return t, x


@dataclass
class Paddle:
    """The paddle's particles (indices), their x at X = 0, its motion table, and where it is."""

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

    def force(self, particles, dr):
        """The water's push on the paddle, Σ p dr over its wall row (N per metre of width)."""
        i = self.index[particles.kind[self.index] == WALL]
        return float(np.sum(particles.p[i]) * dr)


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
