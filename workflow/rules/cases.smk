rule run_case:
    """One scene, one NetCDF file."""
    input:
        scene="data/scenes/{case}.toml",
    output:
        "results/runs/{case}.nc",
    log:
        "results/logs/{case}.log",
    shell:
        "isph run {input.scene} -o {output} 2> {log}"


rule rigid_validation:
    """The rigid-bed checks of the paper's Figs 4-6, as JSON."""
    input:
        "results/runs/solitary_rigid.nc",
    output:
        "results/validation/solitary_rigid.json",
    script:
        "../scripts/rigid_validation.py"
