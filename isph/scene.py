"""Scene files: everything about one run, read from TOML, checked, resolved to SI dataclasses.

Each section is a frozen dataclass; a field's metadata gives its allowed range, which is what the
checks and the error messages use. Unknown keys, wrong types and values out of range raise
`SceneError` with a one-line message naming the key and the allowed range.
"""

import dataclasses
import functools
import json
import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import shapely
import shapely.validation

from isph.theory import GRIMSHAW_LIMIT, SOLITARY_VELOCITIES

FRICTION_LAWS = {"paper": ("grain_diameter", "permeability", "forchheimer"),  # the keys each law reads
                 "engelund": ("grain_diameter", "alpha", "beta")}
FRICTION_KEYS = tuple(dict.fromkeys(k for keys in FRICTION_LAWS.values() for k in keys))  # every law's keys
SOLITARY_LIMIT = 0.78  # highest a/d of a solitary wave (Longuet-Higgins & Fenton 1974: 0.83; 0.78 breaking)


class SceneError(ValueError):
    """A scene that cannot run; the message is one line naming the key and the allowed values."""


def _spec(doc, default=dataclasses.MISSING, **bounds):
    """A field with its documentation and bounds: gt, ge, lt, le, choices, each optional."""
    kwargs = {} if default is dataclasses.MISSING else (
        {"default_factory": lambda: list(default)} if isinstance(default, list) else {"default": default})
    return field(metadata={"doc": doc, **bounds}, **kwargs)


@dataclass(frozen=True)
class Tank:
    length: float = _spec("inside length of the tank (m)", gt=0.0, le=100.0)
    height: float = _spec("height of the side walls (m)", gt=0.0, le=100.0)


@dataclass(frozen=True)
class Water:
    level: float = _spec("still-water level above the tank bottom (m); 0: water only in water_blocks",
                         ge=0.0)
    density: float = _spec("reference density ρ0 (kg/m³)", 1000.0, gt=0.0)
    viscosity: float = _spec("dynamic viscosity μ (Pa·s)", 0.001, ge=0.0, le=10.0)
    gravity: float = _spec("gravitational acceleration g (m/s²)", 9.8, gt=0.0, le=100.0)


@dataclass(frozen=True)
class Initial:
    kind: str = _spec("initial condition", "still", choices=("still", "solitary"))
    amplitude: float = _spec("solitary-wave amplitude a (m)", 0.0, ge=0.0)
    depth: float = _spec("depth d in (25)-(26) (m); 0 means the still-water level", 0.0, ge=0.0)
    crest_x: float = _spec("initial crest position (m)", 0.0, ge=0.0)
    velocity: str = _spec("initial velocity of the paper's wave (25): (26) u = η√(g/d), or the Boussinesq "
                          "u = cη/(d+η); the third-order wave has its own", "paper", choices=("paper", "boussinesq"))
    theory: str = _spec("the solitary wave, its initial fields and the reference of the run: the paper's "
                        "first-order (25)-(26), Grimshaw's (1971) third-order solution of the Euler equations, or "
                        "the Euler equations' own wave (Clamond & Dutykh 2013)", "paper",
                        choices=("paper", "grimshaw", "euler"))


@dataclass(frozen=True)
class Block:
    x0: float = _spec("left edge (m)")
    x1: float = _spec("right edge (m)")
    y0: float = _spec("bottom edge (m)")
    y1: float = _spec("top edge (m)")

    def contains(self, x, y):
        """Mask of the points (x, y) strictly inside the block."""
        return (x > self.x0) & (x < self.x1) & (y > self.y0) & (y < self.y1)


def _without_flat_ends(points):
    """A bed profile less its flat stretches along the tank's bottom at either end: no solid there."""
    start, end = 0, len(points)
    while start + 1 < end and points[start][1] == 0 and points[start + 1][1] == 0:
        start += 1
    while end - 1 > start and points[end - 1][1] == 0 and points[end - 2][1] == 0:
        end -= 1
    return points[start:end]


@dataclass(frozen=True)
class Solid:
    """A solid: a rectangle (x0, x1, y0, y1), a closed polygon, or a bed profile (a polyline, x
    increasing, solid below it down to the tank's bottom). Each is a polygon, `corners`."""

    x0: float = _spec("left edge of a rectangle (m)", 0.0)
    x1: float = _spec("right edge of a rectangle (m)", 0.0)
    y0: float = _spec("bottom edge of a rectangle (m)", 0.0)
    y1: float = _spec("top edge of a rectangle (m)", 0.0)
    polygon: list = _spec("corners [x, y] of a closed polygon, the last point repeating the first (m)", [],
                          points=True)
    bed: list = _spec("points [x, y] of a bed profile, x increasing; solid below it down to y = 0 (m)", [],
                      points=True)

    @property
    def form(self):
        """'polygon', 'bed' or 'rectangle': the keys the solid is given by."""
        return "polygon" if self.polygon else "bed" if self.bed else "rectangle"

    @property
    def corners(self):
        """The polygon's corners, (n, 2), anticlockwise, no point repeated; a rectangle's from its
        top-left corner (so that its left face is its first)."""
        if self.form == "rectangle":
            points = [(self.x0, self.y1), (self.x0, self.y0), (self.x1, self.y0), (self.x1, self.y1)]
        elif self.form == "polygon":
            points = self.polygon[:-1]
        else:
            bed = _without_flat_ends(self.bed)
            points = [(bed[0][0], 0.0), *bed, (bed[-1][0], 0.0)]
        corners = np.array([q for k, q in enumerate(points) if k == 0 or tuple(q) != tuple(points[k - 1])], float)
        if len(corners) > 1 and tuple(corners[0]) == tuple(corners[-1]):
            corners = corners[:-1]
        twice_area = np.sum(corners[:, 0] * np.roll(corners[:, 1], -1) - np.roll(corners[:, 0], -1) * corners[:, 1])
        return corners if twice_area >= 0 else corners[::-1]

    @property
    def faces(self):
        """(a, b): each face from corner a to corner b, (n, 2) each, anticlockwise."""
        corners = self.corners
        return corners, np.roll(corners, -1, axis=0)

    @functools.cached_property
    def shape(self):
        """The solid as a shapely polygon, made once: the health check asks it every step."""
        return shapely.Polygon(self.corners)

    def contains(self, x, y):
        """Mask of the points (x, y) strictly inside the solid (shapely's test for those within its
        bounding box alone: the health check asks every step)."""
        x0, y0, x1, y1 = self.shape.bounds
        mask = (x > x0) & (x < x1) & (y > y0) & (y < y1)
        mask[mask] = shapely.contains_xy(self.shape, x[mask], y[mask])
        return mask


@dataclass(frozen=True)
class PorousBlock(Block):
    porosity: float = _spec("porosity n", gt=0.0, lt=1.0)
    law: str = _spec("friction law: the paper's (17)-(19), or Engelund / van Gent (1995) with alpha and beta",
                     "paper", choices=tuple(FRICTION_LAWS))
    grain_diameter: float = _spec("grain diameter d (m): (18)-(19) for the paper's law (0: give permeability), "
                                  "D50 for Engelund's", 0.0, ge=0.0, le=1.0)
    permeability: float = _spec("intrinsic permeability k_p (m²) when no grain diameter (paper's law)", 0.0,
                                ge=0.0)
    forchheimer: float = _spec("c_f when no grain diameter (paper's law)", 0.0, ge=0.0)
    alpha: float = _spec("Engelund's linear coefficient α (van Gent 1995: 1000)", 0.0, ge=0.0)
    beta: float = _spec("Engelund's quadratic coefficient β (van Gent 1995: 1.1)", 0.0, ge=0.0)
    volume: str = _spec("the water a particle inside stands for: 'block', as much block as outside (the "
                        "paper's), or 'pores', the water fills n of the block (it may start dry)", "block",
                        choices=("block", "pores"))
    bed_decay: float = _spec("N of the wall effect of a packed bed, the porosity n + (1 − n) exp(−N z/D50) "
                             "at a height z over the block's base (Vafai 1984: N = 1-6); 0: n throughout",
                             0.0, ge=0.0, le=20.0)

    @property
    def holds_water(self):
        """Whether its pores hold the water (volume = 'pores'), not the paper's block volume."""
        return self.volume == "pores"

    @property
    def law_keys(self):
        """The coefficient keys the block's law reads."""
        return FRICTION_LAWS[self.law]


@dataclass(frozen=True)
class Paddle:
    motion: str = _spec("the tank's left wall as a piston wavemaker: 'none' (a fixed wall), 'goring' "
                        "(Goring 1978: the solitary wave (25) of height H), 'euler' (Goring's ODE under the "
                        "Euler equations' solitary wave of height H), or 'table' (x(t) from file)", "none",
                        choices=("none", "goring", "euler", "table"))
    height: float = _spec("H of the paddle's solitary wave (m)", 0.0, ge=0.0)
    depth: float = _spec("d of the paddle's motion (m); 0 means the still-water level", 0.0, ge=0.0)
    file: str = _spec("CSV of t_s, x_m: the paddle's position for motion = 'table'", "")


@dataclass(frozen=True)
class Interface:
    model: str = _spec("water/porous interface: the paper's (22)-(24) layer, Gui et al.'s averaged "
                       "4 dr layer, or none", "paper", choices=("paper", "averaged", "none"))
    width: float = _spec("B, the layer width of (22)-(24) (m); 0 means dr", 0.0, ge=0.0)
    search_width: float = _spec("width of the search rectangle for equivalent particles (m); 0 means dr/2",
                                0.0, ge=0.0)


@dataclass(frozen=True)
class Numerics:
    dr: float = _spec("initial particle spacing (m)", gt=0.0, le=1.0)
    t_end: float = _spec("simulated time (s)", gt=0.0, le=1000.0)
    h_over_dr: float = _spec("smoothing length h / dr", 1.3, ge=1.0, le=2.0)
    kernel: str = _spec("smoothing kernel", "cubic", choices=("cubic", "wendland"))
    dt: float = _spec("fixed time step (s); 0 selects the adaptive step (21)", 0.0, ge=0.0, le=1.0)
    courant: float = _spec("C in Δt = C dr/u_max (21)", 0.1, gt=0.0, le=1.0)
    dt_max: float = _spec("largest adaptive time step (s)", 0.001, gt=0.0, le=1.0)
    beta: float = _spec("free-surface threshold β in (20)", 0.98, gt=0.0, lt=1.0)
    surface_divergence: float = _spec("fluid particles with ∇·r below this are free surface too "
                                      "(Lind et al. 2012); 0 turns the test off", 1.5, ge=0.0, lt=2.0)
    interior_divergence: float = _spec("fluid particles with ∇·r (rest volumes m/ρ0) at or above this are "
                                       "not free surface, whatever their ρ*: their kernel support is full; "
                                       "0 turns the test off", 1.9, ge=0.0, le=2.5)
    density_weight: float = _spec("α: PPE source α(ρ0 − ρ*)/(ρ*Δt²) + (1 − α)∇·u*/Δt; 1 is (11)", 0.1,
                                  ge=0.0, le=1.0)
    pressure_gradient: str = _spec("the pressure gradient of (10): Shao & Lo's symmetric form, or the "
                                   "kernel-corrected form over the wet particles (Bonet & Lok 1999)",
                                   "corrected", choices=("symmetric", "corrected"))
    surface_depth: str = _spec("the free-surface particles' depth under the surface, at which they carry "
                               "ρ0 g times it (the corrected gradient): dr/2 for all, or each its own, half the "
                               "distance to its nearest particle under the surface averaged over the surface "
                               "(isph.pressure.surface_depths)",
                               "spacing", choices=("spacing", "own"))
    wall_velocity: str = _spec("the wall particles' velocity in the PPE's ∇·u* (11): their own, or their own "
                               "plus their fluid neighbours' along the face (a free-slip wall: isph.walls.free_slip)",
                               "slip", choices=("own", "slip"))
    wall_contact: bool = _spec("hold fluid particles dr/4 inside the tank walls (the wall_contact stage)", True)
    surface_collisions: bool = _spec("stop two free-surface particles closer than 0.8 dr from closing on each other, "
                                     "as a perfectly inelastic collision (the surface_collisions stage)", False)
    shifting: bool = _spec("Fickian particle shifting with its free-surface treatment and Taylor velocity "
                           "correction (Lind et al. 2012; Skillen et al. 2013; the shifting stage)", False)
    shifting_coefficient: float = _spec("A in the shifting's diffusion coefficient D = A h |u| Δt (Skillen et al. "
                                        "2013 use 1-6)", 6.0, gt=0.0, le=20.0)
    drag: str = _spec("integration of the porous friction over a step", "exact",
                      choices=("exact", "explicit"))
    solver: str = _spec("pressure solver", "amg", choices=("amg", "cg", "direct"))
    tolerance: float = _spec("relative residual of the pressure solve", 1e-6, gt=0.0, le=0.01)
    max_iterations: int = _spec("iterations allowed to the pressure solve", 2000, ge=1)
    max_speed: float = _spec("speed that stops the run as unstable (m/s); 0: 10√(g·tank.height)", 0.0, ge=0.0)
    max_volume_change: float = _spec("change of the water's volume (the water_volume series) since the start that "
                                     "stops the run as unstable (%); 0: none", 5.0, ge=0.0, le=100.0)

    @property
    def h(self):
        """Smoothing length (m)."""
        return self.h_over_dr * self.dr


@dataclass(frozen=True)
class Output:
    times: list = _spec("times at which particle fields are written (s)", [])
    gauges: list = _spec("x of the wave gauges (m)", [])
    probes: list = _spec("points [x, y] of the pressure probes (m; isph.probes)", [], points=True)
    sections: list = _spec("x of the volume sections: the water's volume beyond each is sampled, and its "
                           "rise since t = 0 is the volume that has crossed it, the overtopping over a "
                           "structure whose lee face it stands at (m)", [])
    crest: bool = _spec("track the crest height and position", True)
    interval: float = _spec("time between samples of the crest, gauges and volume (s)", 0.01,
                            gt=0.0, le=10.0)


@dataclass(frozen=True)
class Scene:
    name: str = _spec("scene name")
    tank: Tank = _spec("the tank")
    water: Water = _spec("water properties and level")
    numerics: Numerics = _spec("numerical parameters")
    initial: Initial = _spec("initial condition", Initial())
    output: Output = _spec("what is written", Output())
    solids: list = _spec("solid blocks inside the tank", [])
    water_blocks: list = _spec("extra rectangles of water (e.g. a dam-break column)", [])
    porous: list = _spec("porous blocks", [])
    interface: Interface = _spec("water/porous interface", Interface())
    paddle: Paddle = _spec("piston wavemaker (isph.paddle)", Paddle())

    @property
    def wave_depth(self):
        """d of (25)-(26): the scene's value, or the still-water level."""
        return self.initial.depth or self.water.level

    def to_dict(self):
        return dataclasses.asdict(self)

    def to_json(self):
        return json.dumps(self.to_dict(), sort_keys=True)

    @classmethod
    def from_json(cls, text):
        """The scene `to_json` wrote (as a result file stores it), checked and resolved again."""
        raw = json.loads(text)
        return parse_scene(raw, name=raw.pop("name"))


SECTIONS = {"tank": Tank, "water": Water, "numerics": Numerics, "initial": Initial, "output": Output,
            "interface": Interface, "paddle": Paddle}
BLOCK_LISTS = {"solids": Solid, "water_blocks": Block, "porous": PorousBlock}


def _bounds_text(meta):
    if "choices" in meta:
        return "one of " + ", ".join(repr(c) for c in meta["choices"])
    lo = (f"> {meta['gt']}" if "gt" in meta else f">= {meta['ge']}" if "ge" in meta else "")
    hi = (f"< {meta['lt']}" if "lt" in meta else f"<= {meta['le']}" if "le" in meta else "")
    return " and ".join(b for b in (lo, hi) if b) or "any value"


def _check_value(key, value, f):
    meta, kind = f.metadata, f.type
    if kind is float and isinstance(value, int) and not isinstance(value, bool):
        value = float(value)
    if kind is list and meta.get("points"):
        if not isinstance(value, list) or not all(
                isinstance(q, list) and len(q) == 2 and all(isinstance(c, (int, float)) and not isinstance(c, bool)
                                                            for c in q) for q in value):
            raise SceneError(f"{key}: expected a list of points [x, y], got {value!r}")
        return [[float(c) for c in q] for q in value]
    if kind is list:
        if not isinstance(value, list) or not all(isinstance(v, (int, float)) and not isinstance(v, bool)
                                                  for v in value):
            raise SceneError(f"{key}: expected a list of numbers, got {value!r}")
        return [float(v) for v in value]
    if not isinstance(value, kind) or (kind is not bool and isinstance(value, bool)):
        raise SceneError(f"{key}: expected {kind.__name__}, got {type(value).__name__} {value!r}")
    if isinstance(value, float) and not math.isfinite(value):
        raise SceneError(f"{key}: must be finite, got {value!r}")
    ok = ((meta.get("gt") is None or value > meta["gt"]) and (meta.get("ge") is None or value >= meta["ge"])
          and (meta.get("lt") is None or value < meta["lt"]) and (meta.get("le") is None or value <= meta["le"])
          and (meta.get("choices") is None or value in meta["choices"]))
    if not ok:
        raise SceneError(f"{key} = {value!r} is out of range: allowed {_bounds_text(meta)}")
    return value


def _build(cls, table, prefix):
    if not isinstance(table, dict):
        raise SceneError(f"{prefix}: expected a table, got {type(table).__name__}")
    fields = {f.name: f for f in dataclasses.fields(cls)}
    unknown = sorted(set(table) - set(fields))
    if unknown:
        raise SceneError(f"{prefix}.{unknown[0]}: unknown key; allowed keys: {', '.join(fields)}")
    values = {}
    for name, f in fields.items():
        if name in table:
            values[name] = _check_value(f"{prefix}.{name}", table[name], f)
        elif f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
            raise SceneError(f"{prefix}.{name}: missing ({f.metadata['doc']})")
    return cls(**values)


def _apply_override(raw, assignment):
    """Apply one ``section.key=value`` (value in TOML syntax; bare words are strings); for a list
    of blocks (``porous``, ``solids``, ``water_blocks``) the key is set in every block."""
    path, sep, text = assignment.partition("=")
    keys = path.strip().split(".")
    if not sep or len(keys) != 2 or keys[0] not in {**SECTIONS, **BLOCK_LISTS}:
        raise SceneError(f"--set {assignment!r}: expected section.key=value with section one of "
                         + ", ".join({**SECTIONS, **BLOCK_LISTS}))
    try:
        value = tomllib.loads(f"v = {text.strip()}")["v"]
    except tomllib.TOMLDecodeError:
        value = text.strip()
    if keys[0] in BLOCK_LISTS:  # e.g. porous.grain_diameter=0.001: every porous block
        if not raw.get(keys[0]):
            raise SceneError(f"--set {assignment!r}: the scene has no [[{keys[0]}]] blocks")
        for block in raw[keys[0]]:
            block[keys[1]] = value
    else:
        raw.setdefault(keys[0], {})[keys[1]] = value


def parse_scene(raw, name="scene"):
    """Check a scene given as nested dicts (the TOML content) and resolve it."""
    fields = {f.name for f in dataclasses.fields(Scene)} - {"name"}
    unknown = sorted(set(raw) - fields)
    if unknown:
        raise SceneError(f"{unknown[0]}: unknown section; allowed sections: {', '.join(sorted(fields))}")
    for section in ("tank", "water", "numerics"):
        if section not in raw:
            raise SceneError(f"[{section}]: missing section")
    parts = {key: _build(cls, raw[key], key) for key, cls in SECTIONS.items() if key in raw}
    for key, cls in BLOCK_LISTS.items():
        blocks = raw.get(key, [])
        if not isinstance(blocks, list):
            raise SceneError(f"{key}: expected an array of tables [[{key}]]")
        parts[key] = [_build(cls, b, f"{key}[{k}]") for k, b in enumerate(blocks)]
    scene = Scene(name=name, **parts)
    check_scene(scene)
    return _resolve_defaults(scene)


def _resolve_defaults(s):
    """Replace the defaults that scale with dr ("0 means dr") by their values, so that the scene
    stored in the output says what was used."""
    i, dr = s.interface, s.numerics.dr
    return dataclasses.replace(s, interface=dataclasses.replace(
        i, width=i.width or dr, search_width=i.search_width or 0.5 * dr))


def check_scene(s):
    """Checks that tie several keys together."""
    L, H, dr = s.tank.length, s.tank.height, s.numerics.dr
    if s.water.level > H:
        raise SceneError(f"water.level = {s.water.level} is out of range: allowed <= tank.height = {H}")
    if s.water.level == 0 and not s.water_blocks:
        raise SceneError("water.level = 0 is out of range: allowed > 0 unless [[water_blocks]] give the water")
    span = min(L, s.water.level or H)
    if dr > span / 4:
        raise SceneError(f"numerics.dr = {dr} is out of range: allowed <= {span / 4} "
                         "(four particles across the water depth and the tank)")
    _on_the_lattice("tank.length", L, dr)
    _on_the_lattice("water.level", s.water.level, dr)
    for k, b in enumerate(s.solids):
        _check_solid(s, k, b)
    for key in ("solids", "water_blocks", "porous"):
        for k, b in enumerate(getattr(s, key)):
            if key == "solids" and b.form != "rectangle":
                continue
            if not (0 <= b.x0 < b.x1 <= L and 0 <= b.y0 < b.y1 <= H):
                raise SceneError(f"{key}[{k}] = ({b.x0}, {b.x1}) x ({b.y0}, {b.y1}) is out of range: "
                                 f"allowed 0 <= x0 < x1 <= {L}, 0 <= y0 < y1 <= {H}")
            for edge in ("x0", "x1", "y0", "y1"):
                _on_the_lattice(f"{key}[{k}].{edge}", getattr(b, edge), dr)
    for k, b in enumerate(s.porous):
        _check_porous(s, k, b)
    if s.numerics.surface_depth == "own" and s.numerics.pressure_gradient != "corrected":
        raise SceneError("numerics.surface_depth = 'own' is out of range: allowed only with "
                         "numerics.pressure_gradient = 'corrected' (the symmetric one holds the surface at 0)")
    if s.initial.kind == "solitary":
        a, d = s.initial.amplitude, s.wave_depth
        if d <= 0:
            raise SceneError("initial.depth = 0 is out of range: a solitary wave needs water.level > 0 or depth > 0")
        if a <= 0:
            raise SceneError("initial.amplitude = 0 is out of range: allowed > 0 for a solitary wave")
        if a / d > SOLITARY_LIMIT:
            raise SceneError(f"initial.amplitude / depth = {a / d:.3g} is out of range: allowed <= "
                             f"{SOLITARY_LIMIT} (the solitary-wave limit)")
        if s.initial.theory == "grimshaw" and a / d > GRIMSHAW_LIMIT:
            raise SceneError(f"initial.amplitude / depth = {a / d:.3g} is out of range: allowed <= "
                             f"{GRIMSHAW_LIMIT} for initial.theory = 'grimshaw' (its third order holds no higher)")
        if s.initial.theory in SOLITARY_VELOCITIES and s.initial.velocity != "paper":
            raise SceneError(f"initial.velocity = {s.initial.velocity!r} is out of range: allowed only with "
                             f"initial.theory = 'paper' (the {s.initial.theory} wave has its own velocity)")
        if not 0 < s.initial.crest_x < L:
            raise SceneError(f"initial.crest_x = {s.initial.crest_x} is out of range: allowed 0 < x < {L}")
        if s.water.level + a > H:
            raise SceneError(f"initial.amplitude = {a} is out of range: crest above tank.height = {H}")
    _check_paddle(s)
    for t in s.output.times:
        if not 0 < t <= s.numerics.t_end:
            raise SceneError(f"output.times: {t} is out of range: allowed 0 < t <= numerics.t_end = "
                             f"{s.numerics.t_end}")
    if s.output.times != sorted(s.output.times):
        raise SceneError("output.times: must be increasing")
    for key in ("gauges", "sections"):
        for x in getattr(s.output, key):
            if not 0 < x < L:
                raise SceneError(f"output.{key}: {x} is out of range: allowed 0 < x < tank.length = {L}")
    for x, y in s.output.probes:
        if not (0 <= x <= L and 0 <= y <= H):
            raise SceneError(f"output.probes: [{x}, {y}] is out of range: allowed 0 <= x <= tank.length = {L}, "
                             f"0 <= y <= tank.height = {H}")
    if s.numerics.dt:
        u0 = initial_speed(s)
        if u0 > 0 and s.numerics.dt > s.numerics.courant * dr / u0:
            raise SceneError(f"numerics.dt = {s.numerics.dt} is out of range: allowed <= "
                             f"{s.numerics.courant * dr / u0:.3g} = courant·dr/u_max at t = 0 (21)")


def _check_paddle(s):
    """The paddle's wave within the solitary limit; a stroke, given or its wave's, inside the tank."""
    from isph.paddle import WAVES, paddle_stroke  # here, not at the top: isph.paddle imports read_table from this module

    p, L = s.paddle, s.tank.length
    if p.motion in WAVES:
        d = p.depth or s.water.level
        if p.height <= 0 or d <= 0:
            raise SceneError(f"paddle.height = {p.height} is out of range: allowed > 0 over water > 0 m deep")
        if p.height / d > SOLITARY_LIMIT:
            raise SceneError(f"paddle.height / depth = {p.height / d:.3g} is out of range: allowed <= "
                             f"{SOLITARY_LIMIT} (the solitary-wave limit)")
        stroke = paddle_stroke(s)
    elif p.motion == "table":
        try:
            t, x = read_table(p.file).T
        except (OSError, ValueError, IndexError) as err:
            raise SceneError(f"paddle.file = {p.file!r}: not a readable CSV of t_s, x_m ({err})") from None
        if t.size < 2 or np.any(np.diff(t) <= 0) or t[0] < 0 or np.min(x) < 0:
            raise SceneError(f"paddle.file = {p.file!r}: allowed t_s >= 0 increasing, x_m >= 0, two rows or more")
        stroke = float(np.max(x))
    else:
        return
    if stroke >= L:
        raise SceneError(f"paddle stroke = {stroke:.4g} m is out of range: allowed < tank.length = {L}")


def _check_solid(s, k, b):
    """One form of solid; a polygon closed, with three corners or more, not crossing itself; a bed
    profile of two points or more, x increasing; either inside the tank."""
    key, L, H = f"solids[{k}]", s.tank.length, s.tank.height
    given = [name for name in ("polygon", "bed") if getattr(b, name)]
    edges = [name for name in ("x0", "x1", "y0", "y1") if getattr(b, name)]
    if given and (edges or len(given) > 1):
        raise SceneError(f"{key}.{(given[1:] + edges)[0]}: not used with {key}.{given[0]} (a solid is a rectangle "
                         "x0, x1, y0, y1, or a polygon, or a bed)")
    if b.form == "polygon":
        points = b.polygon
        if points[0] != points[-1]:
            raise SceneError(f"{key}.polygon is open: its last point {points[-1]} is not its first {points[0]}")
        if len(b.corners) < 3:
            raise SceneError(f"{key}.polygon has {len(b.corners)} corners: allowed 3 or more")
    elif b.form == "bed":
        points = b.bed
        x = [q[0] for q in points]
        if len(points) < 2 or any(x1 <= x0 for x0, x1 in zip(x, x[1:])):
            raise SceneError(f"{key}.bed = {points}: allowed two points or more with x increasing")
    else:
        return
    if not all(0 <= qx <= L and 0 <= qy <= H for qx, qy in points):
        raise SceneError(f"{key}.{b.form} = {points} is out of range: allowed 0 <= x <= {L}, 0 <= y <= {H}")
    shape = b.shape
    if not shape.is_valid or shape.area <= 0:
        raise SceneError(f"{key}.{b.form} crosses itself or has no area ({shapely.validation.explain_validity(shape)})")


def _check_porous(s, k, b):
    """A porous block: its law's coefficients, and water in it from the start unless its pores
    hold the water (an emergent block fills and drains: volume = 'pores')."""
    key = f"porous[{k}]"
    for name in FRICTION_KEYS:
        if getattr(b, name) and name not in b.law_keys:
            raise SceneError(f"{key}.{name} = {getattr(b, name)} is not used by law {b.law!r}: it reads "
                             + ", ".join(b.law_keys))
    if b.law == "paper" and not (b.grain_diameter or b.permeability):
        raise SceneError(f"{key}: give grain_diameter (> 0) or permeability (> 0)")
    if b.law == "engelund":
        for name in b.law_keys:
            if getattr(b, name) <= 0:
                raise SceneError(f"{key}.{name} = {getattr(b, name)} is out of range: allowed > 0 for law 'engelund'")
    if b.holds_water:
        if s.numerics.pressure_gradient != "corrected":
            raise SceneError(f"{key}.volume = 'pores' needs numerics.pressure_gradient = 'corrected' "
                             "(the symmetric gradient divides by the pores' apparent density)")
        if s.numerics.shifting:
            raise SceneError(f"{key}.volume = 'pores' needs numerics.shifting = false (the shift evens out "
                             "the particles' spacing, which the pores make 1/√n wider)")
        if b.bed_decay and not b.grain_diameter:
            raise SceneError(f"{key}.bed_decay = {b.bed_decay} needs {key}.grain_diameter > 0 (its profile "
                             "decays over grains D50 across)")
        if b.bed_decay and not _rests_on_the_bed(s, b):
            raise SceneError(f"{key}.bed_decay = {b.bed_decay} needs the block to rest on the bed or a solid: "
                             f"{key}.y0 = {b.y0} has water or air under it")
        return
    covered = b.y1 <= s.water.level or any(
        w.x0 < b.x1 and w.x1 > b.x0 and w.y0 <= b.y1 <= w.y1 for w in s.water_blocks)
    if not covered:
        raise SceneError(f"{key}.y1 = {b.y1} is out of range: allowed <= water.level = {s.water.level} "
                         f"(a block reaching above the water needs {key}.volume = 'pores')")
    if b.bed_decay:
        raise SceneError(f"{key}.bed_decay = {b.bed_decay} needs {key}.volume = 'pores' (the bed's profile is "
                         "laid in the pores' water)")


def _rests_on_the_bed(s, b):
    """Whether a block's base lies on the tank's bed, or on solids all along it (seven points dr/2
    under it)."""
    if b.y0 <= 0:
        return True
    x, y = np.linspace(b.x0, b.x1, 9)[1:-1], np.full(7, b.y0 - 0.5 * s.numerics.dr)
    under = np.zeros(x.size, bool)
    for solid in s.solids:
        under |= solid.contains(x, y)
    return bool(under.all())


def _on_the_lattice(key, value, dr):
    """The particles fill cells of side dr from the bed and the left wall, so an edge that is not
    a whole number of spacings moves to the nearest cell face: the water depth at dr = 0.015 m
    would be 0.195 m for water.level = 0.2."""
    cells = value / dr
    if abs(cells - round(cells)) > 1e-6 * max(1.0, cells):
        raise SceneError(f"{key} = {value} is out of range: allowed whole multiples of numerics.dr = {dr} "
                         f"(it is {cells:.4g} spacings; the particles would put it at {round(cells) * dr:.6g})")


def initial_speed(s):
    """Largest speed of the initial condition: (26), the Boussinesq form, or the third-order or
    Euler wave, at the crest's surface."""
    if s.initial.kind != "solitary":
        return 0.0
    a, d, g = s.initial.amplitude, s.wave_depth, s.water.gravity
    if s.initial.theory in SOLITARY_VELOCITIES:
        return float(SOLITARY_VELOCITIES[s.initial.theory](0.0, d + a, 0.0, a, d, 0.0, g)[0])
    if s.initial.velocity == "paper":
        return a * math.sqrt(g / d)
    return math.sqrt(g * (d + a)) * a / (d + a)


def read_table(path):
    """The rows of a CSV table (a scene's paddle motion, a reference measurement): one header line
    of column names, comment lines starting with #, as a 2-D array of numbers. genfromtxt reads the
    header line, which follows the comments, as a row of NaN: it is left out."""
    data = np.genfromtxt(path, delimiter=",", comments="#", skip_header=1, ndmin=2)
    return data[~np.isnan(data).any(axis=1)]


def load_scene(path, overrides=()):
    """Read a TOML scene file, apply ``section.key=value`` overrides, check and resolve it."""
    path = Path(path)
    try:
        raw = tomllib.loads(path.read_text())
    except FileNotFoundError:
        raise SceneError(f"{path}: no such scene file") from None
    except tomllib.TOMLDecodeError as err:
        raise SceneError(f"{path}: not valid TOML ({err})") from None
    for assignment in overrides:
        _apply_override(raw, assignment)
    return parse_scene(raw, name=path.stem)
