# isph workflow: every run writes one NetCDF file under results/runs/; analysis is a separate rule.
configfile: "config/config.yaml"


include: "workflow/rules/cases.smk"


rule reproduce_all:
    name: "reproduce-all"
    input:
        expand("results/runs/{case}.nc", case=config["cases"]),
        "results/validation/solitary_rigid.json",
