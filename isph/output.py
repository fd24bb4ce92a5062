"""NetCDF output, written as the run goes (CF 1.8; particles in the trajectory layout of H.4).

Dimensions: ``trajectory`` (one per particle) × ``time`` (the output times) for particle fields;
``step`` for per-step diagnostics; ``sample`` (and ``gauge``) for the sampled time series. Steps
and samples are held in memory and written, and the file synced, at each field output, each
checkpoint and the end (writing each sample as it came cost a run more than sampling: README,
Speed): a run killed half-way keeps everything up to its last field output, and a resumed one
(`isph.checkpoint`) loses nothing. The global attribute ``status`` is "running" until the run
ends, then "complete" or "failed" (with ``failure``): a file that does not say "complete" is not
a finished run.
"""

import datetime
import importlib.metadata
import json
import platform
import subprocess
import sys
from pathlib import Path

import netCDF4
import numpy as np

import isph
from isph.scene import SceneError

FIELDS = {  # name: (units, long_name, dtype)
    "x": ("m", "horizontal position", "f8"),
    "y": ("m", "vertical position", "f8"),
    "u": ("m s-1", "horizontal velocity", "f4"),
    "v": ("m s-1", "vertical velocity", "f4"),
    "p": ("Pa", "pressure", "f4"),
    "rho": ("kg m-3", "density", "f4"),
    "free_surface": ("1", "free-surface flag (20)", "i1"),
}
STEP_SERIES = {
    "step_time": ("s", "time at the end of the step"),
    "dt": ("s", "time step"),
    "courant": ("1", "C = Δt u_max / dr of the step, to compare with (21)"),
    "ppe_iterations": ("1", "iterations of the pressure solve"),
    "ppe_residual": ("1", "relative residual of the pressure solve"),
    "wall_time": ("s", "wall-clock time since the first step began"),
    "wall_contacts": ("1", "fluid particles held back at a solid (a tank wall or a block) in the step"),
}
SAMPLE_SERIES = {
    "sample_time": ("s", "time of the sample"),
    "crest_height": ("m", "crest elevation above the still-water level"),
    "crest_x": ("m", "crest position"),
    "fluid_volume": ("m2", "fluid volume Σ m/ρ (per metre of width)"),
    "water_volume": ("m2", "water volume Σ (ρ0_i/ρ0) m/ρ, ρ0_i the rest density (n̄ ρ0 where pores hold the "
                     "water), with the free-surface particles, whose kernel sums are truncated, at "
                     "their rest density (per metre of width)"),
    "max_speed": ("m s-1", "largest fluid speed"),
    "front_x": ("m", "surge front: the largest x of a fluid particle"),
    "water_top": ("m", "height of the highest fluid particle (above tank.height: water thrown over the top "
                       "of the walls of the tank, which has no lid)"),
    "runup": ("m", "run-up: the highest wet point of the sloping faces above the still-water level "
                     "(isph.runup; NaN without one)"),
    "paddle_x": ("m", "position of the wavemaker's face (NaN without one)"),
}
SAMPLE_ARRAYS = ("gauge_elevation", "probe_pressure", "volume_beyond", "wall_push")  # a sample's values along
# its gauge, probe, section and side
SOLID_FORCE = ("solid_force_x", "solid_force_y")  # the solids' forces (isph.loads), a column per solid


def _git():
    here = Path(__file__).resolve().parent
    try:
        rev = subprocess.run(["git", "-C", str(here), "rev-parse", "HEAD"], capture_output=True,
                             text=True, check=True).stdout.strip()
        dirty = bool(subprocess.run(["git", "-C", str(here), "status", "--porcelain"],
                                    capture_output=True, text=True, check=True).stdout.strip())
        return rev, dirty
    except (OSError, subprocess.CalledProcessError):
        return "unknown", True


def _history_line():
    """A CF history entry: the UTC time and the command line."""
    return f"{_utc_now()} {' '.join(sys.argv)}"


def _utc_now():
    return datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%dT%H:%M:%SZ")


def versions():
    """The versions that made the file. xarray's is read from its installed metadata: importing it
    (and pandas with it) only for this slowed every run's start (README, Speed)."""
    import numba
    import scipy

    return {"isph": isph.__version__, "python": platform.python_version(), "numpy": np.__version__,
            "numba": numba.__version__, "scipy": scipy.__version__, "netCDF4": netCDF4.__version__,
            "xarray": importlib.metadata.version("xarray")}


class Writer:
    """Creates the file at start, appends fields, steps and samples, and marks how the run ended."""

    def __init__(self, path, scene, particles, gauges, extra_attrs=None):
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        ds = self.ds = netCDF4.Dataset(self.path, "w", format="NETCDF4")
        rev, dirty = _git()
        ds.setncatts({
            "Conventions": "CF-1.8", "featureType": "trajectory", "title": f"isph run of {scene.name}",
            "source": f"isph {isph.__version__} (incompressible SPH)",
            "date_created": _utc_now(), "history": _history_line(), "git_commit": rev, "git_dirty": int(dirty),
            "versions": json.dumps(versions()), "scene": scene.to_json(), "status": "running",
            "n_particles": particles.n, "n_fluid": particles.n_fluid, **(extra_attrs or {})})
        ds.createDimension("trajectory", particles.n)
        ds.createDimension("time", None)
        ds.createDimension("step", None)
        ds.createDimension("sample", None)
        ds.createDimension("gauge", len(gauges))
        ds.createDimension("probe", len(scene.output.probes))
        ds.createDimension("section", len(scene.output.sections))
        ds.createDimension("solid", len(scene.solids))
        ds.createDimension("side", 2)
        self._var("trajectory", "i4", ("trajectory",), "1", "particle index", cf_role="trajectory_id")
        ds["trajectory"][:] = np.arange(particles.n)
        self._var("kind", "i1", ("trajectory",), "1", "particle kind",
                  flag_values=np.array([0, 1, 2], "i1"), flag_meanings="fluid wall dummy")
        ds["kind"][:] = particles.kind
        self._var("mass", "f8", ("trajectory",), "kg m-1", "particle mass (4), per metre of width")
        ds["mass"][:] = particles.m
        self._var("time", "f8", ("time",), "s", "time", standard_name="time")
        for name, (units, long_name, dtype) in FIELDS.items():
            self._var(name, dtype, ("trajectory", "time"), units, long_name, zlib=True,
                      chunksizes=(particles.n, 1))
        for name, (units, long_name) in STEP_SERIES.items():
            self._var(name, "i4" if name in ("ppe_iterations", "wall_contacts") else "f8", ("step",), units, long_name)
        for name, (units, long_name) in SAMPLE_SERIES.items():
            self._var(name, "f8", ("sample",), units, long_name)
        self._var("gauge_x", "f8", ("gauge",), "m", "position of the wave gauge")
        ds["gauge_x"][:] = np.asarray(gauges, float)
        self._var("gauge_elevation", "f8", ("sample", "gauge"), "m",
                  "free-surface elevation above the still-water level at the gauge")
        for axis, column in (("x", 0), ("y", 1)):
            self._var(f"probe_{axis}", "f8", ("probe",), "m", f"{axis} of the pressure probe")
            ds[f"probe_{axis}"][:] = np.array([q[column] for q in scene.output.probes], float)
        self._var("probe_pressure", "f8", ("sample", "probe"), "Pa",
                  "pressure at the probe (isph.probes; NaN where it is dry)")
        self._var("section_x", "f8", ("section",), "m", "position of the volume section")
        ds["section_x"][:] = np.asarray(scene.output.sections, float)
        self._var("volume_beyond", "f8", ("sample", "section"), "m2",
                  "water volume beyond the section, at x > section_x, as water_volume counts it (per metre "
                  "of width); its rise since t = 0 is the volume that has crossed the section")
        self._var("wall_push", "f8", ("sample", "side"), "N m-1",
                  "the water's push on the tank's left [:, 0] (the paddle's face, with one) and right [:, 1] "
                  "walls, outwards, per metre of width (isph.loads; NaN at t = 0, before the first pressure solve)")
        for name in SOLID_FORCE:
            self._var(name, "f8", ("sample", "solid"), "N m-1",
                      f"{name[-1]} of the water's pressure force on scene.solids[k], per metre of width (isph.loads)")
        self._steps, self._samples = [], []
        self.records = {"time": 0, "step": 0, "sample": 0}

    @classmethod
    def reopen(cls, path, counts):
        """The writer of a killed run, at the record counts of its checkpoint: records written
        after the checkpoint are written again, with the same values."""
        self = cls.__new__(cls)
        self.path = Path(path)
        try:
            self.ds = netCDF4.Dataset(self.path, "a")
        except OSError as err:
            raise SceneError(f"--resume: cannot open {path} ({err})") from None
        self.ds.setncatts({"status": "running", "history": f"{self.ds.history}\n{_history_line()}"})
        self._steps, self._samples = [], []
        self.records = dict(counts)
        return self

    def counts(self):
        """Records written so far along each growing dimension (all flushed)."""
        self.flush()
        return dict(self.records)

    def _var(self, name, dtype, dims, units, long_name, zlib=False, chunksizes=None, **attrs):
        var = self.ds.createVariable(name, dtype, dims, zlib=zlib, chunksizes=chunksizes)
        var.setncatts({"units": units, "long_name": long_name, **attrs})
        return var

    def fields(self, t, particles, surface):
        k = self.records["time"]
        self.records["time"] += 1
        self.ds["time"][k] = t
        for name in ("x", "y", "u", "v", "p", "rho"):
            self.ds[name][:, k] = getattr(particles, name)
        self.ds["free_surface"][:, k] = surface.astype("i1")
        self.flush()

    def step(self, **values):
        self._steps.append(values)

    def sample(self, solid_force, **values):
        """One sample: the series of SAMPLE_SERIES and SAMPLE_ARRAYS, and the solids' forces,
        (number of solids, 2)."""
        self._samples.append({**values, **{name: solid_force[:, k] for k, name in enumerate(SOLID_FORCE)}})

    def flush(self):
        """Write the steps and samples held in memory, and sync the file."""
        for held, dim, names in ((self._steps, "step", STEP_SERIES),
                                 (self._samples, "sample", [*SAMPLE_SERIES, *SAMPLE_ARRAYS, *SOLID_FORCE])):
            if held:
                k = self.records[dim]
                for name in names:
                    self.ds[name][k:k + len(held)] = np.array([record[name] for record in held])
                self.records[dim] += len(held)
                held.clear()
        self.ds.sync()

    def close(self, status, **attrs):
        self.flush()
        self.ds.setncatts({"status": status, **attrs})
        self.ds.close()
