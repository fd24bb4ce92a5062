# Ways to look at the cases: an XDMF sidecar beside each case's file for ParaView, and an
# animation of each case, rendered from a view run (the case again, with a field output every
# FRAME_INTERVAL s: the cases' own files keep a few output times each).
FRAME_INTERVAL = 0.02  # s: 50 frames to a second of flow, shown at 15 frames a second
VIEW_FIELD = {"dam_break": "speed", "dam_break_porous": "speed", "dam_break_obstacle": "speed", "porous_dam_break": "speed",
              "porous_filling": "speed"}  # the rest are coloured by the pressure deviation
CASES = list(config["cases"])


def frame_times(case):
    t_end = SCENES[case].numerics.t_end
    return [round(FRAME_INTERVAL * i, 9) for i in range(1, int(t_end / FRAME_INTERVAL + 1e-9) + 1)]


VIEWS = expand("results/views/{case}.nc", case=CASES)
XDMF_FILES = expand("results/{folder}/{case}.xdmf", folder=["runs", "views"], case=CASES)
ANIMATIONS = [f"results/animations/{case}__{VIEW_FIELD.get(case, 'pressure_deviation')}.mp4" for case in CASES]


use rule run as view_run with:
    output:
        "results/views/{run}.nc",
    params:
        sets=lambda w: " ".join(f"--set '{o}'" for o in RUNS[w.run][1] + [f"output.times={frame_times(w.run)}"]),
    log:
        "results/logs/views/{run}.log",
    benchmark:
        "results/benchmarks/views/{run}.tsv"


rule export:
    """The ParaView sidecar of one file (`isph export`): no data copied."""
    input:
        "results/{folder}/{case}.nc",
    output:
        "results/{folder}/{case}.xdmf",
    wildcard_constraints:
        folder="runs|views",
        case=one_of(CASES),
    shell:
        "isph export {input}"


rule animate:
    """One case's animation, every frame of its view run (`isph animate`)."""
    input:
        "results/views/{case}.nc",
    output:
        "results/animations/{case}__{field}.mp4",
    log:
        "results/logs/animations/{case}__{field}.log",
    benchmark:
        "results/benchmarks/animations/{case}__{field}.tsv"
    wildcard_constraints:
        case=one_of(CASES),
    shell:
        "isph animate {input} -o {output} --field {wildcards.field} > {log} 2>&1"
