import glob


rule book:
    """The Jupyter Book, executed afresh from the results (a NaN or a missing file fails it)."""
    input:
        expand("results/summaries/{run}.json", run=RUNS),
        expand("results/runs/{run}.nc", run=RUNS),
        TABLE_FILES,
        FLOW_FILES,
        ANIMATIONS,
        sorted(glob.glob("book/*.md")),
        sorted(glob.glob("book/*.py") + glob.glob("book/_ext/*.py")),
        "book/favicon.svg",
        sorted(glob.glob("book/_static/*")),
        "book/_config.yml",
        "book/_toc.yml",
    output:
        "book/_build/html/index.html",
    log:
        "results/logs/book.log",
    shell:
        "jupyter-book build book --all -W > {log} 2>&1 || (tail -30 {log}; exit 1)"
