"""Command line: ``isph run``, ``isph info``, ``isph bench``, ``isph export``, ``isph animate``,
``isph potential-flow``.

Bad input ends with a one-line ``error: ...`` on stderr, exit status 2 and no output file; a run
that goes unstable ends with exit status 3, its file kept and marked "failed".
"""

import argparse
import sys
from pathlib import Path

from isph.scene import SceneError, load_scene


def _progress_bar(t_end):
    """A tqdm bar over simulated time, silent when stderr is not a terminal."""
    from tqdm import tqdm

    bar = tqdm(total=t_end, unit="s", disable=not sys.stderr.isatty(),
               bar_format="{l_bar}{bar}| t={n:.3f}/{total:.3f} s [{elapsed}<{remaining}] {postfix}")

    def update(t, dt, steps_per_second):
        bar.n = t
        bar.set_postfix_str(f"Δt={dt:.2e} s, {steps_per_second:.0f} steps/s", refresh=False)
        bar.refresh()

    return bar, update


def _status(path):
    """The ``status`` attribute of an existing result file, or None."""
    import netCDF4

    if not path.is_file():
        return None
    try:
        with netCDF4.Dataset(path) as ds:
            return getattr(ds, "status", None)
    except OSError:
        return None


def cmd_run(args):
    from isph.run import simulate
    from isph.health import Unstable

    scene = load_scene(args.scene, args.set)
    out = Path(args.output)
    if out.is_dir():
        raise SceneError(f"-o {out}: is a directory; give a file name")
    if args.resume and _status(out) == "complete":
        print(f"{out}: already complete; nothing to resume")
        return 0
    if args.checkpoint_every < 0:
        raise SceneError(f"--checkpoint-every {args.checkpoint_every}: must be ≥ 0 seconds")
    bar, update = _progress_bar(scene.numerics.t_end)
    try:
        summary = simulate(scene, out, progress=update, resume=args.resume,
                           checkpoint_every=args.checkpoint_every)
    except Unstable as err:
        bar.close()
        print(f"unstable: {err} (kept in {out}, marked failed)", file=sys.stderr)
        return 3
    bar.close()
    print(f"{out}: {summary['steps']} steps in {summary['wall_seconds']:.1f} s "
          f"({summary['particle_steps_per_second']:.3g} particle-steps/s)")
    return 0


def cmd_info(args):
    from isph.analysis import describe

    for path in args.files:
        if not Path(path).is_file():
            raise SceneError(f"{path}: no such file")
        print(describe(path))
    return 0


def cmd_bench(args):
    from isph.bench import main as bench

    return bench(args)


def cmd_export(args):
    import time

    from isph.export import export

    start = time.perf_counter()
    out = export(args.file, args.output)
    print(f"{out}: XDMF for ParaView, reading {args.file} ({time.perf_counter() - start:.2f} s)")
    return 0


def cmd_animate(args):
    import time

    from isph.animate import animate

    start = time.perf_counter()
    frames = animate(args.file, args.output, field=args.field, fps=args.fps, dpi=args.dpi)
    print(f"{args.output}: {frames} frames of {args.field} ({time.perf_counter() - start:.1f} s)")
    return 0


def cmd_potential_flow(args):
    from isph.potential_flow import FlowUnstable, write_flow

    scene = load_scene(args.scene, args.set)
    out = Path(args.output)
    if out.is_dir():
        raise SceneError(f"-o {out}: is a directory; give a file name")
    try:
        ds = write_flow(scene, out)
    except FlowUnstable as err:
        print(f"unstable: {err} (no file written)", file=sys.stderr)
        return 3
    print(f"{out}: the potential flow to t = {float(ds.sample_time[-1]):g} s in {ds.attrs['wall_seconds']:.1f} s "
          f"(energy {100 * ds.attrs['energy_change']:+.2g} %)")
    return 0


def _add_set(parser):
    parser.add_argument("--set", action="append", default=[], metavar="SECTION.KEY=VALUE",
                        help="override a scene value (repeatable), e.g. numerics.dr=0.005")


def main(argv=None):
    parser = argparse.ArgumentParser(prog="isph", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="run a scene and write a NetCDF file")
    run.add_argument("scene", help="scene file (TOML)")
    run.add_argument("-o", "--output", required=True, help="NetCDF file to write")
    _add_set(run)
    run.add_argument("--resume", action="store_true",
                     help="carry on a killed run from its checkpoint (<output>.checkpoint)")
    run.add_argument("--checkpoint-every", type=float, default=60.0, metavar="SECONDS",
                     help="wall seconds between checkpoints, taken at samples (0: every sample; default 60)")
    run.set_defaults(func=cmd_run)
    info = sub.add_parser("info", help="summarise NetCDF results")
    info.add_argument("files", nargs="+")
    info.set_defaults(func=cmd_info)
    bench = sub.add_parser("bench", help="particle-steps per second and time per stage")
    bench.add_argument("--scene", default=str(Path(__file__).parent.parent / "data/scenes/solitary_rigid.toml"),
                       help="scene file (TOML; default: the rigid validation case)")
    bench.add_argument("--dr", type=float, nargs="+", help="particle spacings (default: the scene's own)")
    bench.add_argument("--steps", type=int, default=None, help="steps to time (default: the whole run to t_end)")
    bench.add_argument("--solver", nargs="+", default=["amg"], choices=["amg", "cg", "direct"])
    bench.add_argument("--json", help="also write the figures to this JSON file")
    _add_set(bench)
    bench.set_defaults(func=cmd_bench)
    export = sub.add_parser("export", help="write an XDMF sidecar that ParaView opens (no data copied)")
    export.add_argument("file", help="isph result (NetCDF)")
    export.add_argument("-o", "--output", help="XDMF file to write (default: FILE with .xdmf)")
    export.set_defaults(func=cmd_export)
    from isph.animate import FIELDS

    animate = sub.add_parser("animate", help="render the particles at every output time to .mp4 or .gif")
    animate.add_argument("file", help="isph result (NetCDF)")
    animate.add_argument("-o", "--output", required=True, help="video to write: .mp4 (ffmpeg) or .gif")
    animate.add_argument("--field", default="pressure_deviation",
                         help=f"colour by one of {', '.join(FIELDS)} (default pressure_deviation)")
    animate.add_argument("--fps", type=float, default=15.0, help="frames (output times) a second")
    animate.add_argument("--dpi", type=int, default=100, help="pixels an inch (the frame is 12 in wide)")
    animate.set_defaults(func=cmd_animate)
    flow = sub.add_parser("potential-flow", help="a scene's solitary wave under the Euler equations (fully "
                          "nonlinear potential flow, flat bed): the limit its ISPH run converges to")
    flow.add_argument("scene", help="scene file (TOML)")
    flow.add_argument("-o", "--output", required=True, help="NetCDF file to write")
    _add_set(flow)
    flow.set_defaults(func=cmd_potential_flow)
    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except SceneError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
