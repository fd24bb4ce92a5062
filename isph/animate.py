"""``isph animate``: the particles of a result at each output time, coloured by one field, as a
video (.mp4, through ffmpeg) or a .gif (through Pillow); and the drawing the book's snapshots
share with it."""

import json
import shutil
import sys
from pathlib import Path

import numpy as np

from isph.export import open_isph, write_atomically
from isph.scene import SceneError, Solid

FIELDS = {  # name: (label with units, colour map, diverging about 0)
    "pressure_deviation": ("p − ρ0 g (level − y) (Pa)", "coolwarm", True),
    "speed": ("speed |u| (m/s)", "viridis", False),
    "p": ("pressure p (Pa)", "viridis", False),
    "u": ("horizontal velocity u (m/s)", "coolwarm", True),
    "v": ("vertical velocity v (m/s)", "coolwarm", True),
    "rho": ("density ρ (kg/m³)", "viridis", False),
}
WRITERS = (".mp4", ".gif")
BOUNDARY = "#7f7f7f"  # wall and dummy particles
PERCENTILE = 99.5  # colour range: a few splashing particles must not wash out the rest


def scene_of(ds):
    return json.loads(ds.scene)


def field_values(ds, field, k):
    """The field ``field`` of every particle at output ``k`` of the open result ``ds``."""
    if field not in FIELDS:
        raise SceneError(f"--field {field}: unknown; choose one of {', '.join(FIELDS)}")
    if field == "speed":
        return np.hypot(ds["u"][:, k], ds["v"][:, k]).filled(np.nan)
    if field == "pressure_deviation":
        w = scene_of(ds)["water"]
        hydrostatic = w["density"] * w["gravity"] * (w["level"] - ds["y"][:, k])
        return (ds["p"][:, k] - hydrostatic).filled(np.nan)
    return ds[field][:, k].filled(np.nan)


def colour_limits(ds, field, frames):
    """One colour range for all ``frames`` (fluid particles): symmetric about 0 for a diverging
    field, from 0 for speed."""
    fluid = ds["kind"][:] == 0
    values = np.concatenate([field_values(ds, field, k)[fluid] for k in frames])
    values = values[np.isfinite(values)]
    if FIELDS[field][2]:
        top = float(np.percentile(np.abs(values), PERCENTILE)) or 1.0
        return -top, top
    low = 0.0 if field == "speed" else float(np.percentile(values, 100 - PERCENTILE))
    return low, max(float(np.percentile(values, PERCENTILE)), low + 1e-9)


def draw_tank(ax, ds):
    """Porous blocks (shaded sand) and solids (grey) of the scene, on the tank's extent."""
    from matplotlib.patches import Polygon, Rectangle

    sc = scene_of(ds)
    for block in sc["porous"]:
        corner, width, height = (block["x0"], block["y0"]), block["x1"] - block["x0"], block["y1"] - block["y0"]
        ax.add_patch(Rectangle(corner, width, height, facecolor="#d8c08a", alpha=0.5, zorder=0))
        ax.add_patch(Rectangle(corner, width, height, fill=False, edgecolor="#8c6d31", ls="--", lw=1.2, zorder=3))
    for block in sc["solids"]:
        ax.add_patch(Polygon(Solid(**block).corners, facecolor="#555555", zorder=0))
    dr = sc["numerics"]["dr"]
    ax.set(xlim=(-3.5 * dr, sc["tank"]["length"] + 3.5 * dr), ylim=(-3.5 * dr, sc["tank"]["height"] + dr),
           aspect="equal", xlabel="x (m)", ylabel="y (m)")


def marker_size(ax, dr):
    """Scatter size (points²) of a dot one particle spacing across on ``ax``."""
    width_points = ax.get_position().width * ax.figure.get_figwidth() * 72
    return (dr * width_points / np.diff(ax.get_xlim())[0]) ** 2


def fit_markers(fig, ds):
    """Lay the figure out, then size every particle dot to one particle spacing."""
    from matplotlib.collections import PathCollection

    fig.draw_without_rendering()
    dr = scene_of(ds)["numerics"]["dr"]
    for ax in fig.axes:
        for points in ax.collections:
            if isinstance(points, PathCollection):
                points.set_sizes([marker_size(ax, dr)])


def draw_particles(ax, ds, field, k, limits):
    """The particles at output ``k``: fluid coloured by ``field``, walls and dummies grey (sized
    by fit_markers); returns the two scatters, fluid first."""
    fluid = ds["kind"][:] == 0
    x, y = ds["x"][:, k], ds["y"][:, k]
    boundary = ax.scatter(x[~fluid], y[~fluid], s=1, c=BOUNDARY, marker="s", linewidths=0)
    points = ax.scatter(x[fluid], y[fluid], s=1, c=field_values(ds, field, k)[fluid],
                        cmap=FIELDS[field][1], vmin=limits[0], vmax=limits[1], linewidths=0)
    return points, boundary


def move_particles(scatters, ds, field, k):
    """Put the scatters of draw_particles at output ``k``."""
    points, boundary = scatters
    fluid = ds["kind"][:] == 0
    xy = np.column_stack([ds["x"][:, k], ds["y"][:, k]])
    points.set_offsets(xy[fluid])
    points.set_array(field_values(ds, field, k)[fluid])
    boundary.set_offsets(xy[~fluid])


def figure_for(ds, width=12.0, dpi=100):
    """A figure and axes shaped to the tank, with even pixel sizes (the H.264 encoder needs them)."""
    import matplotlib.pyplot as plt

    tank = scene_of(ds)["tank"]
    height = width * 0.8 * tank["height"] / tank["length"] + 1.3
    height = 2 * round(height * dpi / 2) / dpi
    return plt.subplots(figsize=(width, height), dpi=dpi, layout="constrained")


def _writer(output, fps):
    from matplotlib import animation

    if output.suffix == ".gif":
        return animation.PillowWriter(fps=fps)
    if not shutil.which("ffmpeg"):
        raise SceneError(f"-o {output}: ffmpeg is not installed (apt-get install ffmpeg), or write a .gif")
    return animation.FFMpegWriter(fps=fps, codec="libx264", extra_args=["-pix_fmt", "yuv420p"])


def animate(path, output, field="pressure_deviation", fps=15, dpi=100):
    """Render every output time of result ``path`` to ``output`` (.mp4 or .gif); returns frames."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from tqdm import tqdm

    output = Path(output)
    if output.suffix not in WRITERS:
        raise SceneError(f"-o {output}: unknown video type {output.suffix!r}; use one of {', '.join(WRITERS)}")
    if not output.parent.is_dir():
        raise SceneError(f"-o {output}: no such directory {output.parent}")
    if field not in FIELDS:
        raise SceneError(f"--field {field}: unknown; choose one of {', '.join(FIELDS)}")
    if fps <= 0:
        raise SceneError(f"--fps {fps}: must be > 0")
    with open_isph(path) as ds:
        writer = _writer(output, fps)
        times = ds["time"][:]
        frames = range(len(times))
        limits = colour_limits(ds, field, frames)
        fig, ax = figure_for(ds, dpi=dpi)
        name = scene_of(ds)["name"]
        draw_tank(ax, ds)
        scatters = draw_particles(ax, ds, field, 0, limits)
        stamp = ax.set_title(f"{name}: t = {times[0]:.2f} s", loc="left")
        fig.colorbar(scatters[0], ax=ax, label=FIELDS[field][0], fraction=0.04, pad=0.01)
        fit_markers(fig, ds)
        fig.set_layout_engine("none")  # the same layout for every frame

        def render(tmp):
            with writer.saving(fig, str(tmp), dpi):
                for k in tqdm(frames, desc=output.name, unit="frame", file=sys.stderr,
                                   disable=not sys.stderr.isatty()):
                    move_particles(scatters, ds, field, k)
                    stamp.set_text(f"{name}: t = {times[k]:.2f} s")
                    writer.grab_frame()

        try:
            write_atomically(output, render)
        finally:
            plt.close(fig)
    return len(frames)


def snapshot_outputs(ds, count=3):
    """``count`` output indices spread from the first output after t = 0 to the last."""
    n = ds.dimensions["time"].size
    first = 1 if n > 1 and ds["time"][0] == 0 else 0
    return sorted({int(round(k)) for k in np.linspace(first, n - 1, count)})


def snapshot_figure(ds, field, outputs, width=11.0):
    """The particles at each of ``outputs``, coloured by ``field`` on one colour range: stacked for
    a long tank, side by side for a tall one. Returns the figure and the colour range."""
    import matplotlib.pyplot as plt

    tank = scene_of(ds)["tank"]
    aspect = tank["height"] / tank["length"]
    rows, cols = (len(outputs), 1) if aspect < 1 / 3 else (1, len(outputs))
    panel = width / cols
    fig, axs = plt.subplots(rows, cols, figsize=(width, rows * (panel * aspect + 0.5) + 0.3),
                            layout="constrained", squeeze=False, sharex=True, sharey=True)
    limits = colour_limits(ds, field, outputs)
    for ax, k in zip(axs.flat, outputs):
        draw_tank(ax, ds)
        points = draw_particles(ax, ds, field, k, limits)[0]
        ax.set_title(f"t = {ds['time'][k]:.2f} s", loc="left", fontsize=9)
        ax.label_outer()
    fig.colorbar(points, ax=axs, label=FIELDS[field][0], fraction=0.04 if cols == 1 else 0.02, pad=0.01)
    fit_markers(fig, ds)
    return fig, limits
