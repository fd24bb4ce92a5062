rule run:
    """One run, one NetCDF file. A run that goes unstable (exit 3) keeps its file, marked failed:
    that is a result (the summaries and the stability page report it), not a workflow error."""
    input:
        scene=lambda w: RUNS[w.run][0],
    output:
        "results/runs/{run}.nc",
    params:
        sets=lambda w: " ".join(f"--set '{o}'" for o in RUNS[w.run][1]),
    log:
        "results/logs/{run}.log",
    benchmark:
        "results/benchmarks/{run}.tsv"
    wildcard_constraints:
        run=one_of(SIMULATED),
    priority: lambda w: cost(w.run)
    # one thread a run: two single-threaded runs side by side do more work than one on two threads
    # (README, Speed)
    threads: 1
    shell:
        "NUMBA_NUM_THREADS={threads} isph run {input.scene} -o {output} {params.sets} > {log} 2>&1 || [ $? -eq 3 ]"


rule same_run:
    """A run whose resolved scene is another run's: a copy of that run's file, not a second run."""
    input:
        lambda w: f"results/runs/{SAME_AS[w.run]}.nc",
    output:
        "results/runs/{run}.nc",
    wildcard_constraints:
        run=one_of(SAME_AS),
    shell:
        "cp {input} {output}"


rule potential_flow:
    """The case's start under the Euler equations (`isph potential-flow`): the crest that its runs
    converge to, against which the convergence page splits their error from (25)'s."""
    input:
        scene=lambda w: RUNS[w.case][0],
    output:
        "results/flows/{case}.nc",
    params:
        sets=lambda w: " ".join(f"--set '{o}'" for o in RUNS[w.case][1]),
    log:
        "results/logs/flows/{case}.log",
    benchmark:
        "results/benchmarks/flows/{case}.tsv"
    wildcard_constraints:
        case=one_of(FLOWS),
    threads: 1
    shell:
        "isph potential-flow {input.scene} -o {output} {params.sets} > {log} 2>&1"


rule summary:
    """The figures' numbers of one run (errors against theory, wall time, particle-steps)."""
    input:
        run="results/runs/{run}.nc",
        rigid=lambda w: "results/runs/solitary_rigid.nc" if w.run == "solitary_porous" else [],
        measured=lambda w: MEASURED.get(SCENES[w.run].name, (None, []))[1],
    output:
        "results/summaries/{run}.json",
    params:
        measurement=lambda w: MEASURED.get(SCENES[w.run].name, (None, None))[0],
    benchmark:
        "results/benchmarks/summary/{run}.tsv"
    script:
        "../scripts/summary.py"


rule tables:
    """Sweep tables: interface width and model; dr and solver tolerance (error against wall time);
    the convergence sweeps and their observed orders."""
    input:
        expand("results/summaries/{run}.json", run=RUNS),
    output:
        **{table: f"results/tables/{table}.csv" for table in [*TABLES, "orders"]},
    benchmark:
        "results/benchmarks/tables.tsv"
    params:
        tables=TABLES,
    script:
        "../scripts/tables.py"
