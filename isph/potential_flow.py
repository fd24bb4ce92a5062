"""The paper's start evolved by the Euler equations themselves: the fully nonlinear potential flow
of inviscid, irrotational water over a flat bed between two walls, the limit that the rigid case's
ISPH runs converge to as dr and Δt fall, but for the water's viscosity.

Zakharov's surface equations (Zakharov 1968; Craig & Sulem 1993, J. Comput. Phys. 108:73) for the
elevation η(x, t) and the surface potential φ̃(x, t) = φ(x, η, t):

    η_t = −η_x φ̃_x + (1 + η_x²) W,    φ̃_t = −g η − ½ φ̃_x² + ½ (1 + η_x²) W²,

W = ∂φ/∂y at the surface, from Laplace's equation with φ = φ̃ there, ∂φ/∂y = 0 on the bed and
∂φ/∂x = 0 on the walls. It is solved in the depth σ = (y + d)/(d + η) ∈ [0, 1], where it reads
Φ_xx + 2σ_x Φ_xσ + (σ_x² + 1/D²) Φ_σσ + σ_xx Φ_σ = 0 (D = d + η, σ_x = −σ D_x/D,
σ_xx = σ (2 D_x²/D² − D_xx/D)): a cosine series in x (the walls' mirror images), Chebyshev
collocation in σ, GMRES preconditioned by the flat surface's operator, which is one small solve per
cosine mode (the σ-transform of Bingham & Zhang 2007, J. Eng. Math. 58:211, made spectral). Fourth-order Runge-Kutta in time, with the exponential filter of Hou & Li (2007,
J. Comput. Phys. 226:379) against aliasing.

The paper's start, (25) with (26) u = η √(g/d), v = 0, is irrotational (u depends on x alone), and
the first pressure solve projects it on the divergence-free flows by a gradient ∇q with q = 0 at the
surface: its surface potential stays φ̃(x) = √(g/d) ∫₀ˣ η dx' (`surface_potential`). How far that flow's crest drifts
from (25)'s constant a is the part of the rigid case's error that no spacing removes (the
convergence page, "The paper's start, evolved by the Euler equations").
"""

from dataclasses import dataclass

import numpy as np

FILTER_ORDER = 36  # Hou & Li's filter exp(−36 (m/N)^36): a mode at 2/3 of N loses 2e-5 a step, the last all
GMRES_TOLERANCE = 1e-11  # relative residual of Laplace's solve: the volume then kept to 1e-8 over a run


@dataclass(frozen=True)
class Tank:
    """N points x_j = (j + ½) L/N across a tank of length L, water d deep at rest under gravity g;
    ``levels`` Chebyshev points in depth."""

    length: float
    depth: float
    gravity: float
    points: int
    levels: int

    @property
    def x(self):
        return (np.arange(self.points) + 0.5) * self.length / self.points


def _mirrored_series(f):
    """rfft of f and its mirror image along the last axis: the cosine series over the period 2L
    that the walls' images make (its mode q has wavenumber π q/L, its phase k (x − dx/2))."""
    return np.fft.rfft(np.concatenate([f, f[..., ::-1]], axis=-1), axis=-1)


def _chebyshev(n):
    """Gauss-Lobatto points s_i = cos(π i/n), i = 0..n, and the differentiation matrix on them
    (Trefethen 2000, Spectral Methods in MATLAB, cheb.m)."""
    s = np.cos(np.pi * np.arange(n + 1) / n)
    c = np.ones(n + 1)
    c[0] = c[-1] = 2.0
    c *= (-1.0) ** np.arange(n + 1)
    ds = s[:, None] - s[None, :]
    d = np.outer(c, 1.0 / c) / (ds + np.eye(n + 1))
    d -= np.diag(d.sum(axis=1))
    return s, d


class FlowUnstable(RuntimeError):
    """The flow blew up or Laplace's solve failed: when, and why."""


class Laplace:
    """W = ∂φ/∂y at the surface from φ̃ (the module docstring), for one `Tank`."""

    def __init__(self, tank):
        self.tank = tank
        n, m = tank.points, tank.levels - 1
        s, d = _chebyshev(m)
        self.sigma = (1.0 + s) / 2.0  # row 0 the surface (σ = 1), row m the bed (σ = 0)
        self.d1 = 2.0 * d  # d/dσ
        self.d2 = self.d1 @ self.d1
        self.k = np.pi * np.arange(n + 1) / tank.length  # wavenumbers of the mirrored period 2L
        self.filter = np.exp(-FILTER_ORDER * (np.arange(n + 1) / n) ** FILTER_ORDER)
        self.flat_inverse = self._flat_inverse(tank.depth)
        self.last = np.zeros((m, n))  # the last solve's Ψ, the next one's start

    def derivatives(self, f):
        """∂f/∂x and ∂²f/∂x² along the last axis, spectrally, over the walls' mirror images."""
        n = self.tank.points
        f_hat = _mirrored_series(f)
        ik = 1j * self.k
        ik[-1] = 0.0  # the Nyquist mode has no odd part
        fx = np.fft.irfft(ik * f_hat, 2 * n, axis=-1)[..., :n]
        fxx = np.fft.irfft(-self.k**2 * f_hat, 2 * n, axis=-1)[..., :n]
        return fx, fxx

    def smooth(self, f):
        """Hou & Li's filter, applied to the mirrored series."""
        n = self.tank.points
        return np.fft.irfft(self.filter * _mirrored_series(f), 2 * n)[:n]

    def _flat_inverse(self, depth):
        """Per cosine mode, the inverse of Φ_σσ/depth² − k² Φ on the rows under the surface, its
        bed row Φ_σ = 0 (Φ = 0 at the surface): the preconditioner."""
        m = self.tank.levels - 1
        operators = np.empty((self.k.size, m, m))
        for q, k in enumerate(self.k):
            a = self.d2[1:, 1:] / depth**2 - k**2 * np.eye(m)
            a[-1] = self.d1[-1, 1:]
            operators[q] = np.linalg.inv(a)
        return operators

    def _apply_flat_inverse(self, r):
        n = self.tank.points
        out = np.einsum("qij,jq->iq", self.flat_inverse, _mirrored_series(r))
        return np.fft.irfft(out, 2 * n, axis=1)[:, :n]

    def surface_velocity(self, eta, phi):
        """W = ∂φ/∂y at the surface for elevation η and surface potential φ̃ on the tank's points."""
        from scipy.sparse.linalg import LinearOperator, gmres

        n, m = self.tank.points, self.tank.levels - 1
        depth = self.tank.depth + eta
        dx, dxx = self.derivatives(depth)
        sigma = self.sigma[:, None]
        sx = -sigma * dx / depth
        sxx = sigma * (2.0 * dx**2 / depth**2 - dxx / depth)
        syy = sx**2 + 1.0 / depth**2

        def operator(flat):
            """The σ-transformed Laplacian of Ψ (Φ = φ̃ + Ψ, Ψ = 0 at the surface) on the rows under
            the surface, with the bed row ∂Ψ/∂σ."""
            psi = np.zeros((m + 1, n))
            psi[1:] = flat.reshape(m, n)
            psi_x, psi_xx = self.derivatives(psi)
            lap = psi_xx + 2.0 * sx * (self.d1 @ psi_x) + syy * (self.d2 @ psi) + sxx * (self.d1 @ psi)
            lap[-1] = self.d1[-1] @ psi
            return lap[1:].ravel()

        rhs = np.zeros((m, n))
        rhs[:-1] = -self.derivatives(phi)[1]  # −φ̃_xx, the lifted surface value's Laplacian
        size = m * n
        a = LinearOperator((size, size), matvec=operator)
        precondition = LinearOperator((size, size), matvec=lambda r: self._apply_flat_inverse(r.reshape(m, n)).ravel())
        solution, info = gmres(a, rhs.ravel(), x0=self.last.ravel(), M=precondition, rtol=GMRES_TOLERANCE,
                               atol=0.0, restart=60, maxiter=20)
        if info != 0:
            raise FlowUnstable(f"Laplace's solve did not converge (GMRES info {info}) with the crest at "
                               f"{eta.max():.4g} m, x = {self.tank.x[np.argmax(eta)]:.3f} m")
        self.last = solution.reshape(m, n)
        psi_sigma = self.d1[0, 1:] @ self.last
        return psi_sigma / depth


def tendencies(laplace, eta, phi, w=None):
    """(η_t, φ̃_t) of Zakharov's equations (the module docstring); ``w``, W if already solved for."""
    g = laplace.tank.gravity
    w = laplace.surface_velocity(eta, phi) if w is None else w
    eta_x = laplace.derivatives(eta)[0]
    phi_x = laplace.derivatives(phi)[0]
    slope = 1.0 + eta_x**2
    return -eta_x * phi_x + slope * w, -g * eta - 0.5 * phi_x**2 + 0.5 * slope * w**2


def step(laplace, eta, phi, dt):
    """One fourth-order Runge-Kutta step, then the filter."""
    k1 = tendencies(laplace, eta, phi)
    k2 = tendencies(laplace, eta + 0.5 * dt * k1[0], phi + 0.5 * dt * k1[1])
    k3 = tendencies(laplace, eta + 0.5 * dt * k2[0], phi + 0.5 * dt * k2[1])
    k4 = tendencies(laplace, eta + dt * k3[0], phi + dt * k3[1])
    eta = eta + dt / 6.0 * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0])
    phi = phi + dt / 6.0 * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1])
    return laplace.smooth(eta), laplace.smooth(phi)


def energy(laplace, eta, phi):
    """Kinetic plus potential energy per unit width, ½ ∫ φ̃ (φ_n ds) dx + ½ g ∫ η² dx, where
    φ_n ds = (W (1 + η_x²) − η_x φ̃_x) dx is the flux through the surface: conserved by the flow."""
    w = laplace.surface_velocity(eta, phi)
    eta_x, phi_x = laplace.derivatives(eta)[0], laplace.derivatives(phi)[0]
    dx = laplace.tank.length / laplace.tank.points
    flux = w * (1.0 + eta_x**2) - eta_x * phi_x
    return 0.5 * np.sum(phi * flux) * dx + 0.5 * laplace.tank.gravity * np.sum(eta**2) * dx


def _clenshaw_curtis(n):
    """Weights of Clenshaw-Curtis quadrature over [−1, 1] on the Gauss-Lobatto points cos(π i/n)
    (Trefethen 2000, Spectral Methods in MATLAB, clencurt.m)."""
    theta = np.pi * np.arange(n + 1) / n
    w, v = np.zeros(n + 1), np.ones(n - 1)
    inner = theta[1:-1]
    if n % 2 == 0:
        w[0] = w[-1] = 1.0 / (n**2 - 1)
        for k in range(1, n // 2):
            v -= 2.0 * np.cos(2 * k * inner) / (4 * k**2 - 1)
        v -= np.cos(n * inner) / (n**2 - 1)
    else:
        w[0] = w[-1] = 1.0 / n**2
        for k in range(1, (n - 1) // 2 + 1):
            v -= 2.0 * np.cos(2 * k * inner) / (4 * k**2 - 1)
    w[1:-1] = 2.0 * v / n
    return w


def wall_pushes(laplace, eta, phi, density):
    """The water's push on the left and the right wall, ∫ p dy from the bed to the surface (N per
    metre of width), by Bernoulli's p/ρ = −φ_t − ½ φ_y² − g y there (φ_x = 0 on a wall; y from the
    still level). φ_t is harmonic, ∂φ_t/∂n = 0 on the bed and the walls, and at the surface
    φ̃_t − W η_t (the chain rule on φ̃ = φ(x, η, t)): the same Laplace solve with that surface value.
    Clenshaw-Curtis quadrature over the depth's Chebyshev points."""
    tank, n = laplace.tank, laplace.tank.points
    keep = laplace.last.copy()  # the flow's own warm start
    w = laplace.surface_velocity(eta, phi)
    potential = np.vstack([np.zeros((1, n)), laplace.last]) + phi  # Φ on the depth's rows, the surface first
    eta_t, phi_t = tendencies(laplace, eta, phi, w)
    rate = phi_t - w * eta_t
    laplace.surface_velocity(eta, rate)
    phi_rate = np.vstack([np.zeros((1, n)), laplace.last]) + rate
    laplace.last = keep
    walls = [0.0, tank.length]

    def at_walls(field):
        return np.array([elevation_at(tank, row, walls) for row in field])  # (levels, 2)

    depth = tank.depth + elevation_at(tank, eta, walls)
    phi_y = at_walls(laplace.d1 @ potential) / depth
    y = laplace.sigma[:, None] * depth - tank.depth
    p = -density * (at_walls(phi_rate) + 0.5 * phi_y**2 + tank.gravity * y)
    return depth * (0.5 * _clenshaw_curtis(tank.levels - 1) @ p)  # σ = (1 + s)/2


def surface_potential(tank, u):
    """φ̃ = ∫₀ˣ u dx' for a velocity u(x) uniform over the depth with v = 0, as (26) is, after the
    first projection (the module docstring), integrated term by term from u's mirrored series (its
    mean's part exactly)."""
    n = tank.points
    half = tank.length / (2 * n)  # the series' phase is k (x − dx/2): its first sample is at dx/2
    u_hat = _mirrored_series(u) / (2 * n)
    k = np.pi * np.arange(1, n) / tank.length
    waves = np.exp(1j * np.outer(tank.x - half, k)) - np.exp(-1j * half * k)
    return u_hat[0].real * tank.x + (2.0 * u_hat[1:n] * waves / (1j * k)).real.sum(axis=1)


def elevation_at(tank, eta, points):
    """η at any points of the tank, summed from its mirrored series (spectral interpolation)."""
    n = tank.points
    e_hat = _mirrored_series(eta) / (2 * n)
    weight = np.full(n + 1, 2.0)
    weight[0], weight[-1] = 1.0, 0.0
    k = np.pi * np.arange(n + 1) / tank.length
    phase = np.exp(1j * np.outer(np.asarray(points, float) - tank.length / (2 * n), k))
    return (phase * (weight * e_hat)).real.sum(axis=1)


def evolve(laplace, eta, phi, dt, t_end, every):
    """(η, φ̃) from t = 0 to t_end (a whole number of steps dt) in `laplace`'s tank, yielding
    (t, η, φ̃) at t = 0 and every ``every`` steps."""
    yield 0.0, eta, phi
    for n in range(1, int(round(t_end / dt)) + 1):
        eta, phi = step(laplace, eta, phi, dt)
        if not (np.all(np.isfinite(eta)) and np.all(np.isfinite(phi))):
            where = laplace.tank.x[np.flatnonzero(~np.isfinite(eta + phi))[0]]
            raise FlowUnstable(f"non-finite surface at t = {n * dt:.4g} s, x = {where:.3f} m")
        if n % every == 0:
            yield n * dt, eta, phi


# The solver's points SPACING apart, LEVELS in depth, STEP in time: its crest is then within 1e-4 a
# of a run at twice the points and levels and half the step (README, Using it)
SPACING = 0.008  # m
LEVELS = 13
STEP = 0.002  # s


def scene_start(scene):
    """The `Tank` and (η, φ̃) at t = 0 of a scene's solitary wave: the paper's (25) with (26) or the
    Boussinesq velocity, or the Euler wave (`isph.euler_wave`). One-line `SceneError` for a scene
    that is not a solitary wave on a flat bed between two walls, which is all this flow holds."""
    from isph.euler_wave import euler_elevation, euler_surface_potential
    from isph.scene import SceneError
    from isph.theory import solitary_celerity, solitary_elevation

    s = scene
    if s.initial.kind != "solitary":
        raise SceneError(f"initial.kind = {s.initial.kind!r}: the potential flow starts from a solitary wave only")
    for key in ("solids", "water_blocks", "porous"):
        if getattr(s, key):
            raise SceneError(f"{key}: the potential flow holds a flat bed between two walls only, none allowed")
    if s.paddle.motion != "none":
        raise SceneError(f"paddle.motion = {s.paddle.motion!r}: the potential flow holds fixed walls only ('none')")
    if s.initial.theory == "grimshaw":
        raise SceneError("initial.theory = 'grimshaw': allowed 'paper' or 'euler' (the third-order velocity "
                         "is irrotational only to its order, so its projection is not a potential flow)")
    a, d, g, x0 = s.initial.amplitude, s.water.level, s.water.gravity, s.initial.crest_x
    if abs(s.wave_depth - d) > 1e-12:
        raise SceneError(f"initial.depth = {s.initial.depth}: must be 0 or the still-water level {d} here")
    tank = Tank(s.tank.length, d, g, int(np.ceil(s.tank.length / SPACING)), LEVELS)
    x = tank.x
    if s.initial.theory == "euler":
        return tank, euler_elevation(x, 0.0, a, d, x0, g), euler_surface_potential(x, a, d, x0, g)
    eta = solitary_elevation(x, 0.0, a, d, x0, g)
    u = eta * np.sqrt(g / d) if s.initial.velocity == "paper" else solitary_celerity(a, d, g) * eta / (d + eta)
    return tank, eta, surface_potential(tank, u)


def crest(tank, eta, dr):
    """Crest height and position as `isph.surface.crest` fits them: H sech²(k (x − x_c)) on stations
    dr apart over the peak ± 1.44/k0, k0 = √(3H/(4d³)) from the peak."""
    from isph.surface import fit_crest_near

    top = int(np.argmax(eta))
    return fit_crest_near(lambda stations: elevation_at(tank, eta, stations), float(eta[top]), float(tank.x[top]),
                          tank.depth, dr)


def write_flow(scene, path):
    """Evolve the scene's wave to ``numerics.t_end`` and write its crest samples and the walls'
    pushes (every ``output.interval``, the names an `isph run` file gives them), the volume ∫η dx,
    and η at the output times; written whole or not at all."""
    import os
    import time

    import xarray as xr

    from isph.output import versions

    start = time.perf_counter()
    tank, eta, phi = scene_start(scene)
    interval, t_end = scene.output.interval, scene.numerics.t_end
    dt = interval / np.ceil(interval / STEP - 1e-9)
    every = int(round(interval / dt))
    snapshots = sorted({int(round(t / interval)) for t in scene.output.times if t <= t_end + 1e-9})
    samples, fields = [], []
    laplace = Laplace(tank)
    energy_start = energy(laplace, eta, phi)
    pushes, wall_levels = [], []
    for k, (t, e, p) in enumerate(evolve(laplace, eta, phi, dt, t_end, every)):
        samples.append((t, *crest(tank, e, scene.numerics.dr), np.sum(e) * tank.length / tank.points))
        pushes.append(wall_pushes(laplace, e, p, scene.water.density))
        wall_levels.append(elevation_at(tank, e, [0.0, tank.length]))
        if k in snapshots:
            fields.append(e)
    sample_time, height, position, volume = np.array(samples).T
    metres = {"units": "m"}
    ds = xr.Dataset(
        {"crest_height": ("sample_time", height, metres), "crest_x": ("sample_time", position, metres),
         "volume": ("sample_time", volume, {"units": "m2"}),
         "wall_push": (("sample_time", "side"), np.array(pushes),
                       {"units": "N m-1", "long_name": "the water's push on the left [:, 0] and right [:, 1] "
                                                     "walls, per metre of width (wall_pushes)"}),
         "wall_elevation": (("sample_time", "side"), np.array(wall_levels),
                            {"units": "m", "long_name": "the surface's elevation at the left and right walls"}),
         "eta": (("time", "x"), np.reshape(fields, (len(fields), tank.points)), metres)},
        coords={"sample_time": ("sample_time", sample_time, {"units": "s"}),
                "time": ("time", sample_time[snapshots[:len(fields)]], {"units": "s"}), "x": ("x", tank.x, metres)},
        attrs={"scene": scene.to_json(), "method": "fully nonlinear potential flow (isph.potential_flow)",
               "points": tank.points, "levels": tank.levels, "dt": dt,
               "energy_change": energy(laplace, e, p) / energy_start - 1.0,
               "wall_seconds": time.perf_counter() - start, **versions()})
    partial = f"{path}.partial"
    ds.to_netcdf(partial)
    os.replace(partial, path)
    return ds
