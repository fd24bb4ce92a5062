"""Analysis of the NetCDF results: free-surface profiles, crest history, errors against theory.

Reads only the files (through xarray); never the solver's state.
"""

import numpy as np
import shapely
import xarray as xr

from isph.kernels import KERNELS, kernel_value
from isph.particles import cell_stretch
from isph.porous import block_permeability, particle_volume, pore_height
from isph.scene import Scene, read_table
from isph.runup import has_sloping_face, sloping_faces
from isph.surface import fit_crest_near, surface_height
from isph.theory import (SOLITARY_THEORIES, hydraulic_conductivity, mean_relative_error, porous_wave_height,
                         solitary_celerity, su_mirie_runup, synolakis_runup)

VALIDATION_WINDOW = (0.1, 1.2)  # s: the paper's Figs 4-6 span
PROFILE_EXTENT = 0.05  # profiles are compared where (25) exceeds this fraction of a


def open_result(path):
    """The dataset, with the resolved `Scene` it was run with as ``ds.attrs['scene']``."""
    ds = xr.open_dataset(path)
    ds.attrs["scene"] = Scene.from_json(ds.attrs["scene"])
    return ds


def _wave(scene):
    """a, d, x0 and g of (25)-(26)."""
    return scene.initial.amplitude, scene.wave_depth, scene.initial.crest_x, scene.water.gravity


def reference_wave(scene):
    """The run's own reference: the elevation η(x, t) and celerity of the wave it started from,
    (25) for the paper's wave, the third-order solution for ``initial.theory = 'grimshaw'``."""
    a, d, x0, g = _wave(scene)
    elevation, celerity = SOLITARY_THEORIES[scene.initial.theory]
    return (lambda x, t: elevation(x, t, a, d, x0, g)), float(celerity(a, d, g))


def reference_crest_height(scene):
    """The crest height `isph.surface.crest` would fit to the reference wave itself, on stations
    dr apart: a for (25), whose form the fit has; less than a for the third-order wave, which is
    not a sech² (the crest-height error compares like with like: the convergence page)."""
    a, d, x0, _ = _wave(scene)
    elevation = reference_wave(scene)[0]
    return fit_crest_near(lambda stations: elevation(stations, 0.0), a, x0, d, scene.numerics.dr)[0]


def profile(ds, t, spacing=None):
    """Free-surface elevation η(x) above the still-water level at the output time nearest t."""
    sc = ds.attrs["scene"]
    numerics = sc.numerics
    dr = numerics.dr
    snap = ds.sel(time=t, method="nearest")
    fluid = (ds["kind"] == 0).values
    x, y = snap["x"].values[fluid], snap["y"].values[fluid]
    stretch = cell_stretch(sc, ds["mass"].values[fluid])
    stations = np.arange(dr, sc.tank.length - dr / 2, spacing or dr)
    eta = surface_height(x, y, stations, dr, numerics.h, KERNELS[numerics.kernel],
                         particle_volume(sc.porous, x, y, dr, stretch)) - sc.water.level
    return stations, eta, float(snap["time"])


def profile_rms(ds, t):
    """RMS of η − the run's reference wave over the wave's extent (where the reference > 5 % of a),
    divided by a."""
    a = ds.attrs["scene"].initial.amplitude
    x, eta, t_out = profile(ds, t)
    ref = reference_wave(ds.attrs["scene"])[0](x, t_out)
    inside = (ref > PROFILE_EXTENT * a) & np.isfinite(eta)
    return float(np.sqrt(np.mean((eta[inside] - ref[inside]) ** 2)) / a)


def water_level(ds, settle=1.0):
    """The still-water level's record: the mean surface elevation η over the profile's stations
    that have water (over a wet tank, (1/L)∫η dx) at each field output time, and its drift, the
    slope of a straight line through the outputs from ``settle`` seconds on (the first second
    holds the surface particles' settling from the lattice). Mass is exact in SPH; this says what
    the particles' spacing does to the water they stand for."""
    times = ds["time"].values
    level = np.array([np.nanmean(profile(ds, t)[1]) for t in times])
    late = times >= settle - 1e-9
    slope = float(np.polyfit(times[late], level[late], 1)[0]) if np.count_nonzero(late) >= 2 else np.nan
    return {"time": times.tolist(), "mean_eta": level.tolist(), "settle": settle,
            "drift_per_second": slope}


def submerged_surface(ds, depth=3.0):
    """The fluid particles flagged free surface that lie more than ``depth`` × dr below the free
    surface η(x) above them, at each field output time: points of surface pressure inside the
    water, which (20) alone makes where the particles' disorder lowers ρ* below β ρ0
    (numerics.interior_divergence)."""
    sc = ds.attrs["scene"]
    dr, level = sc.numerics.dr, sc.water.level
    fluid = ds["kind"].values == 0
    counts = []
    for t in ds["time"].values:
        stations, eta, _ = profile(ds, t)
        snap = ds.sel(time=t)
        x, y = snap["x"].values[fluid], snap["y"].values[fluid]
        flagged = snap["free_surface"].values[fluid].astype(bool)
        top = level + np.interp(x, stations, eta)
        counts.append(int(np.count_nonzero(flagged & (y < top - depth * dr))))
    return {"time": ds["time"].values.tolist(), "count": counts, "depth_over_dr": depth}


def bed_height(scene, x):
    """The top of the highest solid under each x (the tank's bed, 0, where there is none)."""
    dr, H = scene.numerics.dr, scene.tank.height
    nodes = np.arange(int(np.ceil(scene.tank.length / dr)) + 1) * dr
    bed = np.zeros(nodes.size)
    verticals = shapely.linestrings(np.stack([np.column_stack([nodes, np.full(nodes.size, -dr)]),
                                              np.column_stack([nodes, np.full(nodes.size, H)])], axis=1))
    for solid in scene.solids:
        cut = shapely.intersection(verticals, solid.shape)
        bed = np.fmax(bed, np.where(shapely.is_empty(cut), np.nan, shapely.bounds(cut)[:, 3]))
    return np.interp(x, nodes, bed)


def speed_by_depth(ds, t, edges):
    """The fluid's RMS and largest speed at output time ``t``, by the still water's depth over the
    bed where each particle is (bands between ``edges``, m): where a beach at rest moves."""
    sc = ds.attrs["scene"]
    snap = ds.sel(time=t, method="nearest")
    fluid = ds["kind"].values == 0
    x = snap["x"].values[fluid]
    speed = np.hypot(snap["u"].values[fluid], snap["v"].values[fluid])
    depth = sc.water.level - bed_height(sc, x)
    rows = []
    for lo, hi in zip(edges[:-1], edges[1:]):
        band = speed[(depth >= lo) & (depth < hi)]
        rows.append({"depth_from": lo, "depth_to": hi, "particles": int(band.size),
                     "rms_speed": float(np.sqrt(np.mean(band ** 2))) if band.size else np.nan,
                     "max_speed": float(band.max()) if band.size else np.nan})
    return rows


def inside_solids(ds):
    """The fluid particles inside any of the scene's solid blocks at each field output time."""
    solids = ds.attrs["scene"].solids
    fluid = ds["kind"].values == 0
    counts = []
    for k in range(ds.sizes["time"]):
        snap = ds.isel(time=k)
        x, y = snap["x"].values[fluid], snap["y"].values[fluid]
        counts.append(int(sum(np.count_nonzero(b.contains(x, y)) for b in solids)))
    return {"time": ds["time"].values.tolist(), "count": counts}


def water_volume_change(ds):
    """Largest |V/V(0) − 1| of the sampled water volume (`water_volume`), in per cent."""
    volume = ds["water_volume"].values
    return float(100.0 * np.max(np.abs(volume / volume[0] - 1.0)))


def over_the_walls(ds):
    """How far the water rose over the top of the tank's walls (m; the tank has no lid): the
    greatest sample of the highest particle (`water_top`) less tank.height, 0 where it stayed
    below it."""
    return max(float(np.nanmax(ds["water_top"].values)) - ds.attrs["scene"].tank.height, 0.0)


def crossed_volume(ds):
    """(sample, section): the water's volume that has crossed each of ``output.sections`` since
    t = 0 from the left, net, the rise of the volume beyond it (m² per metre of width)."""
    beyond = ds["volume_beyond"].values
    return beyond - beyond[:1]


def water_beyond(scene, x, y, section, points=2001):
    """The water under a surface y(x) (above the tank's bottom, interpolated and held at its ends)
    beyond ``section``, counted as `volume_beyond` counts it: in a block whose pores hold the water
    n (q(y) − y0) over its base (`isph.porous.pore_height`) and all of it over its top, y elsewhere (m² per metre of width;
    the trapezoid rule on ``points`` stations to the tank's end). The solids are left out."""
    stations = np.linspace(section, scene.tank.length, points)
    held = np.interp(stations, x, y)
    for b in scene.porous:
        if b.holds_water:
            inside = (stations > b.x0) & (stations < b.x1) & (held > b.y0)
            level = held[inside]
            held[inside] = (b.y0 + b.porosity * (pore_height(b, np.minimum(level, b.y1)) - b.y0)
                            + np.maximum(level - b.y1, 0.0))
    return float(np.trapezoid(held, stations))


def settled_level(ds, last=0.5):
    """Mean surface height above the tank's bottom at the gauges over the run's last ``last`` s."""
    late = ds["sample_time"].values >= ds.attrs["scene"].numerics.t_end - last
    return float(np.mean(ds["gauge_elevation"].values[late])) + ds.attrs["scene"].water.level


def read_measured_surface(path):
    """A measured free surface: {t: (x, y)} from a CSV of t_s, x_m, eta_m (y above the tank's
    bottom) (`isph.scene.read_table`); t = 0, the initial outline, is left out."""
    data = read_table(path)
    return {float(t): (data[data[:, 0] == t, 1], data[data[:, 0] == t, 2]) for t in np.unique(data[:, 0]) if t > 0}


def against_measured_surface(ds, measured):
    """At each measured time the run reached: the simulated surface height (above the bottom) at
    the measured x, and the RMS difference (m)."""
    sc, out = ds.attrs["scene"], {}
    for t, (x, y) in measured.items():
        if not np.any(np.isclose(ds["time"].values, t, atol=1e-6)):
            continue
        stations, eta, _ = profile(ds, t)
        wet = np.isfinite(eta)
        simulated = np.interp(x, stations[wet], eta[wet] + sc.water.level)
        out[f"{t:g}"] = {"x": x.tolist(), "measured": y.tolist(), "simulated": simulated.tolist(),
                         "rms": float(np.sqrt(np.mean((simulated - y) ** 2)))}
    return out


def read_measured_front(path):
    """A measured surge front (Martin & Moyce 1952): (T, Z) from a CSV of T = t√(2g/a), Z = z/a
    (`isph.scene.read_table`)."""
    T, Z = read_table(path).T
    return T, Z


def against_measured_front(ds, measured):
    """The surge front of a dam break against the measured one, in the measurement's variables:
    a is the width of the scene's first water block (the column), Z = front_x/a at each measured
    T = t√(2g/a) the run reached, where the measured front is still inside the tank; the RMS and
    the largest difference of Z."""
    sc = ds.attrs["scene"]
    column = sc.water_blocks[0]
    a = column.x1 - column.x0
    t_measured, z_measured = measured
    t = ds["sample_time"].values * np.sqrt(2 * sc.water.gravity / a)
    reached = (t_measured <= t[-1]) & (z_measured * a < sc.tank.length)
    z = np.interp(t_measured[reached], t, ds["front_x"].values / a)
    gap = z - z_measured[reached]
    return {"column_width": a, "T": t_measured[reached].tolist(), "measured": z_measured[reached].tolist(),
            "simulated": z.tolist(), "rms": float(np.sqrt(np.mean(gap ** 2))), "largest": float(np.max(np.abs(gap)))}


def crest_at_gauges(ds):
    """The fitted crest (`isph.surface.crest`, the validation's measure) as it passes the gauges:
    the last unbroken run of samples whose crest lies between the first and the last gauge (a
    fit before the wave has formed may land there too, but not in that run); at each gauge the
    time the crest passes it and its height then (linear between samples), and the celerity, the
    least-squares slope of the crest's position against time over those samples."""
    t, height, x = (ds[name].values for name in ("sample_time", "crest_height", "crest_x"))
    gauges = ds["gauge_x"].values
    between = np.isfinite(x) & (x >= gauges.min()) & (x <= gauges.max())
    last = np.flatnonzero(between)[-1]
    first = last
    while first > 0 and between[first - 1]:
        first -= 1
    t, height, x = t[first:last + 1], height[first:last + 1], x[first:last + 1]
    order = np.argsort(x)
    return (np.interp(gauges, x[order], t[order]), np.interp(gauges, x[order], height[order]),
            float(np.polyfit(t, x, 1)[0]))


WALL_CLEARANCE = 1.0  # m: a crest this near the end wall already meets its own front's reflection


def travelling_crest(ds, height):
    """The fitted crest's samples (t, crest height, position) while a formed wave of about
    ``height`` travels: above half that height, and short of the end wall by WALL_CLEARANCE."""
    t, h, x = (ds[name].values for name in ("sample_time", "crest_height", "crest_x"))
    travelling = np.isfinite(x) & (h > 0.5 * height) & (x <= ds.attrs["scene"].tank.length - WALL_CLEARANCE)
    return t[travelling], h[travelling], x[travelling]


def far_travel(ds):
    """A wave started as an initial condition, carried past the validation window
    (`travelling_crest`): its crest against the reference's fitted one (`reference_crest_height`)
    where the window ends and where the track ends, and its celerity, the least-squares slope of
    the crest's position against time from the window's start to the track's end, against the
    reference's."""
    sc = ds.attrs["scene"]
    t, h, x = travelling_crest(ds, sc.initial.amplitude)
    reference, celerity_theory = reference_crest_height(sc), reference_wave(sc)[1]
    end = int(np.argmin(np.abs(t - VALIDATION_WINDOW[1])))
    moving = t >= VALIDATION_WINDOW[0] - 1e-9
    celerity = float(np.polyfit(t[moving], x[moving], 1)[0])
    return {"window_x": float(x[end]), "window_ratio": float(h[end] / reference), "last_x": float(x[-1]),
            "last_ratio": float(h[-1] / reference), "celerity": celerity, "celerity_theory": celerity_theory,
            "celerity_error_percent": 100.0 * (celerity / celerity_theory - 1.0)}


def paddle_validation(ds):
    """A paddle-made solitary wave (`crest_at_gauges`) against its target: the crest's height at
    each gauge against H, the celerity against c = √(g(d + H)) (the celerity of (25) of that
    height, Goring's wave; the Euler wave's is 0.23 % lower at H/d = 0.3), whichever the motion."""
    sc = ds.attrs["scene"]
    target, depth = sc.paddle.height, sc.paddle.depth or sc.water.level
    arrival, height, celerity = crest_at_gauges(ds)
    expected = float(solitary_celerity(target, depth, sc.water.gravity))
    return {"gauge_x": ds["gauge_x"].values.tolist(), "arrival": arrival.tolist(), "height": height.tolist(),
            "height_ratio": (height / target).tolist(),
            "height_error_percent_max": float(100 * np.max(np.abs(height / target - 1))),
            "celerity": celerity, "celerity_expected": expected,
            "celerity_error_percent": 100 * (celerity / expected - 1)}


RUNUP_WINDOW = 0.1  # s: the running median of the run-up series over this span, which a particle
# hopping alone up the dry slope for a few samples does not move (the run-up page draws both)


def running_median(t, values, window):
    """The median of ``values`` over the samples within ±window/2 of each sample time."""
    return np.array([np.nanmedian(values[np.abs(t - tk) <= 0.5 * window + 1e-9]) for tk in t])


def runs_up(scene):
    """Whether the scene's wave runs up a beach: a solitary wave and a sloping face, whose check is
    the run-up (`runup_validation`), not the crest over a flat bed."""
    return scene.initial.kind == "solitary" and has_sloping_face(scene)


def runup_validation(ds):
    """The run-up (`isph.runup`) against Synolakis's law (`isph.theory.synolakis_runup`): the
    greatest of its running median over RUNUP_WINDOW (held to the law), and its greatest sample,
    for the wave's H/d on the slope 1 : cot β of the beach's face."""
    sc = ds.attrs["scene"]
    a, b = sloping_faces(sc)
    run, rise = np.abs(b[0] - a[0])
    depth, height = sc.wave_depth, sc.initial.amplitude
    runup, t = ds["runup"].values, ds["sample_time"].values
    smooth = running_median(t, runup, RUNUP_WINDOW)
    k, peak = int(np.nanargmax(smooth)), float(np.nanmax(runup))
    law = float(synolakis_runup(height, depth, run / rise))
    return {"height_over_depth": height / depth, "cot_beta": float(run / rise), "runup": float(smooth[k]),
            "runup_over_depth": float(smooth[k] / depth), "time": float(t[k]), "law_over_depth": law / depth,
            "runup_over_dr": float(smooth[k] / sc.numerics.dr), "error_percent": float(100 * (smooth[k] / law - 1)),
            "peak_over_depth": peak / depth, "peak_error_percent": float(100 * (peak / law - 1)),
            "window": RUNUP_WINDOW}


REFLECTING = 0.1  # of the Euler push's rise over the still water's: the samples of the reflection


def wall_validation(ds, flow):
    """A wave against the right wall (`data/scenes/solitary_wall.toml`): the push on it and the
    run-up there against the same start under the Euler equations (``flow``, an `isph
    potential-flow` file: its `wall_push` and `wall_elevation`) and Su & Mirie's run-up
    (`isph.theory.su_mirie_runup`). The largest push of each and when; the RMS difference of the
    pushes over the reflection, where the Euler push has risen over the still water's by more than
    REFLECTING of its rise, their median and largest difference there and when; the run-up R, the
    highest particle's top (its centre plus dr/2) above d."""
    sc = ds.attrs["scene"]
    d = sc.water.level
    t, push = ds["sample_time"].values, ds["wall_push"].values[:, 1]
    ft, euler = flow["sample_time"].values, flow["wall_push"].values[:, 1]
    still = 0.5 * sc.water.density * sc.water.gravity * d**2
    k, j = int(np.nanargmax(push)), int(np.argmax(euler))
    both = (ft >= t[1] - 1e-9) & (ft <= t[-1] + 1e-9)  # t = 0 has no push yet
    reflecting = both & (euler - still > REFLECTING * (euler[j] - still))
    difference = np.interp(ft[reflecting], t[1:], push[1:]) - euler[reflecting]
    rms, worst = float(np.sqrt(np.mean(difference**2))), int(np.argmax(np.abs(difference)))
    runup = float(np.nanmax(ds["water_top"].values)) + 0.5 * sc.numerics.dr - d
    euler_runup = float(np.max(flow["wall_elevation"].values[:, 1]))
    return {"still_push": still, "push_peak": float(push[k]), "push_peak_time": float(t[k]),
            "euler_push_peak": float(euler[j]), "euler_push_peak_time": float(ft[j]),
            "push_peak_error_percent": float(100 * (push[k] / euler[j] - 1)),
            "push_rms": rms, "push_rms_percent_of_rise": 100 * rms / float(euler[j] - still),
            "push_median_difference": float(np.median(np.abs(difference))),
            "push_largest_difference": float(difference[worst]),
            "push_largest_difference_time": float(ft[reflecting][worst]),
            "runup": runup, "euler_runup": euler_runup, "su_mirie_runup": float(su_mirie_runup(sc.initial.amplitude, d)),
            "runup_error_percent": float(100 * (runup / euler_runup - 1))}


def crest_history(ds, window=VALIDATION_WINDOW):
    """Sample times, crest heights and positions inside ``window``."""
    t = ds["sample_time"].values
    inside = (t >= window[0] - 1e-9) & (t <= window[1] + 1e-9)
    return t[inside], ds["crest_height"].values[inside], ds["crest_x"].values[inside]


def crest_validation(ds):
    """Crest celerity and crest-height error (%) against the run's reference wave
    (`reference_wave`), of an `isph run` file or an `isph potential-flow` one."""
    t, height, position = crest_history(ds)
    celerity = float(np.polyfit(t, position, 1)[0])
    theory = reference_wave(ds.attrs["scene"])[1]
    height_theory = reference_crest_height(ds.attrs["scene"])
    return {
        "celerity": celerity, "celerity_theory": theory,
        "celerity_error_percent": 100.0 * (celerity - theory) / theory,
        "crest_height_theory": height_theory,
        "crest_height_mre_percent": mean_relative_error(height, np.full_like(height, height_theory)),
        "height_ratio_mean": float(np.mean(height) / height_theory),
        "initial_height_ratio": float(ds["crest_height"].values[0] / height_theory),
    }


def rigid_validation(ds):
    """The paper's rigid-bed checks against the run's reference wave: `crest_validation` and the
    profile RMS / a at each output time of the validation window."""
    times = [float(tt) for tt in ds["time"].values if tt >= VALIDATION_WINDOW[0] - 1e-9]
    return {**crest_validation(ds), "profile_rms_over_a": {f"{tt:g}": profile_rms(ds, tt) for tt in times}}


def against_flow(ds, flow):
    """A run's crest against the potential flow of its own start (`isph.potential_flow`), sample by
    sample over the validation window: the height's mean relative error (%) and mean ratio, and the
    celerity's error (%), each fitted as `crest_validation` fits it."""
    t, height, position = crest_history(ds)
    t_flow, height_flow, position_flow = crest_history(flow)
    if t_flow[0] > t[0] + 1e-9 or t_flow[-1] < t[-1] - 1e-9:
        raise ValueError(f"the flow's samples ({t_flow[0]:g}-{t_flow[-1]:g} s) do not cover the run's")
    reference = np.interp(t, t_flow, height_flow)
    celerity, celerity_flow = (float(np.polyfit(tt, xx, 1)[0]) for tt, xx in ((t, position), (t_flow, position_flow)))
    return {"crest_height_mre_percent": mean_relative_error(height, reference),
            "height_ratio_mean": float(np.mean(height / reference)),
            "celerity_error_percent": 100.0 * (celerity - celerity_flow) / celerity_flow}


def bed_pressure(ds, t, margin=0.1):
    """Mean pressure on the bed line y = 0, Shepard-interpolated from the fluid, wall and dummy
    particles at the output time nearest t, over stations that keep ``margin`` × L from the walls."""
    numerics = ds.attrs["scene"].numerics
    h, L = numerics.h, ds.attrs["scene"].tank.length
    snap = ds.sel(time=t, method="nearest")
    x, y, p = snap["x"].values, snap["y"].values, snap["p"].values
    kernel = KERNELS[numerics.kernel]
    values = []
    for xq in np.arange(margin * L, (1 - margin) * L, numerics.dr):
        near = np.flatnonzero((np.abs(x - xq) < 2 * h) & (np.abs(y) < 2 * h))
        w = np.array([kernel_value(kernel, float(np.hypot(x[j] - xq, y[j])), h) for j in near])
        values.append(np.sum(w * p[near]) / np.sum(w))
    return float(np.mean(values))


def time_averaged_pressure(ds, t, half_window=0.05, cell=None):
    """Fig. 8: fluid pressure averaged over the output snapshots within t ± half_window and over
    square cells (default 2 dr); returns cell centres X, Y, the mean pressure (NaN in cells no
    fluid particle visited) and the hydrostatic ρ0 g (level − y)."""
    sc = ds.attrs["scene"]
    cell = cell or 2 * sc.numerics.dr
    L, H = sc.tank.length, sc.tank.height
    nx, ny = int(np.ceil(L / cell)), int(np.ceil(H / cell))
    total, count = np.zeros((ny, nx)), np.zeros((ny, nx))
    fluid = ds["kind"].values == 0
    times = ds["time"].values
    chosen = np.flatnonzero(np.abs(times - t) <= half_window + 1e-9)
    if chosen.size == 0:
        raise ValueError(f"no output snapshot within {half_window} s of t = {t} s")
    for k in chosen:
        snap = ds.isel(time=int(k))
        x, y, p = (snap[v].values[fluid] for v in ("x", "y", "p"))
        i = np.clip((y / cell).astype(int), 0, ny - 1)
        j = np.clip((x / cell).astype(int), 0, nx - 1)
        np.add.at(total, (i, j), p)
        np.add.at(count, (i, j), 1)
    X, Y = np.meshgrid((np.arange(nx) + 0.5) * cell, (np.arange(ny) + 0.5) * cell)
    with np.errstate(invalid="ignore"):
        mean = total / count
    w = sc.water
    return X, Y, mean, w.density * w.gravity * (w.level - Y), times[chosen]


def describe(path):
    """A few lines on one result file: scene, particles, steps, wall time, status, errors."""
    ds = open_result(path)
    at = ds.attrs
    lines = [f"{path}: scene {at['scene'].name}, status {at['status']}",
             f"  particles {at['n_particles']} ({at['n_fluid']} fluid), steps {at.get('steps', '?')}, "
             f"wall time {float(at.get('wall_seconds', np.nan)):.1f} s, "
             f"{float(at.get('particle_steps_per_second', np.nan)):.3g} particle-steps/s",
             f"  max Courant number {float(at.get('courant_max', np.nan)):.3f} "
             f"({at.get('courant_violations', '?')} steps above (21))"]
    if at["status"] == "failed":
        lines.append(f"  failure: {at.get('failure')}")
    if runs_up(at["scene"]):
        v = runup_validation(ds)
        lines.append(f"  run-up R/d {v['runup_over_depth']:.4f} at t = {v['time']:.2f} s against Synolakis's "
                     f"{v['law_over_depth']:.4f} ({v['error_percent']:+.1f} %)")
    elif at["scene"].output.crest and at["scene"].initial.kind == "solitary" and (
            ds["sample_time"].values.max() >= VALIDATION_WINDOW[1] - 1e-6):
        v = rigid_validation(ds)
        reference = "(25)" if at["scene"].initial.theory == "paper" else "the third-order wave"
        lines.append(f"  against {reference}: celerity {v['celerity']:.4f} m/s vs {v['celerity_theory']:.4f} "
                     f"({v['celerity_error_percent']:+.2f} %), crest-height error "
                     f"{v['crest_height_mre_percent']:.2f} %")
        lines.append("  profile RMS / a: " + ", ".join(f"t={k}: {r:.3f}"
                                                      for k, r in v["profile_rms_over_a"].items()))
        if at["scene"].porous:
            w = porous_validation(ds)
            lines.append(f"  against (27): wave-height error {w['height_mre_percent']:.2f} % over "
                         f"x = {w['x_range'][0]:.2f}-{w['x_range'][1]:.2f} m of crest travel")
    return "\n".join(lines + _loads_and_sections(ds))


def _loads_and_sections(ds):
    """`describe`'s lines on the solids' and the tank's walls' largest pushes and the water past
    each section by the run's end (those the file has)."""
    t, lines = ds["sample_time"].values, []

    def largest(series):
        if np.all(np.isnan(series)):
            return "none sampled"
        i = int(np.nanargmax(np.abs(series)))
        return f"{series[i]:.1f} N/m at t = {t[i]:.2f} s"

    for k in range(ds.sizes.get("solid", 0)):
        lines.append(f"  solid {k}: largest F_x {largest(ds['solid_force_x'].values[:, k])}, "
                     f"largest F_y {largest(ds['solid_force_y'].values[:, k])}")
    if "wall_push" in ds:
        left = "left wall (the paddle)" if np.any(np.isfinite(ds["paddle_x"].values)) else "left wall"
        lines.append(f"  {left}: largest push {largest(ds['wall_push'].values[:, 0])}; "
                     f"right wall: {largest(ds['wall_push'].values[:, 1])}")
    if "section_x" in ds:
        for x, crossed in zip(ds["section_x"].values, crossed_volume(ds).T):
            lines.append(f"  past x = {x:g} m by t = {t[-1]:.2f} s: {crossed[-1]:.5f} m² per metre of width")
    return lines


def porous_validation(ds, rigid=None):
    """Crest height H over the porous bed against (27)-(28), as a function of the distance x the
    crest has travelled; with ``rigid`` (the same wave over a rigid bed) also H_porous/H_rigid
    against (27)/H_i, which takes the numerical damping out."""
    sc = ds.attrs["scene"]
    a, d, x0, g = _wave(sc)
    bed = sc.porous[0]
    k_p = block_permeability(bed)
    K = hydraulic_conductivity(k_p, sc.water.viscosity / sc.water.density, g)
    t, height, position = crest_history(ds, (VALIDATION_WINDOW[0], sc.numerics.t_end))
    x = position - x0
    theory = porous_wave_height(x, a, d, bed.y1 - bed.y0, K, g)
    out = {"K": K, "k_p": k_p, "x_range": [float(x.min()), float(x.max())],
           "height_mre_percent": mean_relative_error(height, theory),
           "height_ratio_mean": float(np.mean(height / theory)),
           "x": x.tolist(), "height": height.tolist(), "theory": theory.tolist(), "t": t.tolist()}
    if rigid is not None:
        rt, rh, _ = crest_history(rigid, (VALIDATION_WINDOW[0], sc.numerics.t_end))
        ratio = height / np.interp(t, rt, rh)
        out["ratio"] = ratio.tolist()
        out["ratio_mre_percent"] = mean_relative_error(ratio, theory / a)
    return out
