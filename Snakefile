# isph workflow. Every run (a case or one sweep point) writes one NetCDF file under results/runs/;
# summaries, tables and the book are separate rules, so a change to a page reruns no simulation.
if not config:  # `--configfile config/quick.yaml` replaces the default instead of merging into it
    configfile: "config/config.yaml"


include: "workflow/rules/common.smk"
include: "workflow/rules/cases.smk"
include: "workflow/rules/views.smk"
include: "workflow/rules/book.smk"


rule reproduce_all:
    name: "reproduce-all"
    input:
        expand("results/runs/{run}.nc", run=RUNS),
        TABLE_FILES,
        FLOW_FILES,
        XDMF_FILES,
        ANIMATIONS,
        "book/_build/html/index.html",
