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
    threads: 2
    shell:
        "NUMBA_NUM_THREADS={threads} isph run {input.scene} -o {output} {params.sets} > {log} 2>&1 || [ $? -eq 3 ]"


rule summary:
    """The figures' numbers of one run (errors against theory, wall time, particle-steps)."""
    input:
        run="results/runs/{run}.nc",
        rigid=lambda w: "results/runs/solitary_rigid.nc" if w.run == "solitary_porous" else [],
    output:
        "results/summaries/{run}.json",
    script:
        "../scripts/summary.py"


rule tables:
    """Sweep tables: interface width and model, dr (error against wall time)."""
    input:
        expand("results/summaries/{run}.json", run=RUNS),
    output:
        interface="results/tables/interface.csv",
        dr="results/tables/dr.csv",
    params:
        runs=RUNS,
        sweeps=config["sweeps"],
    script:
        "../scripts/tables.py"
