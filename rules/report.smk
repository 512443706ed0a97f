# The reproduction report (manuscript/), the browsable offline site and the README's thumbnails and verdict summary.
# Included from the Snakefile.

rule manuscript:
    input:
        list(REPORT_INPUTS.values()),
        source="manuscript/main.typ",
        figures=expand(f"{FIG}/{{fig}}.png", fig=FIGURES),
        tables=expand(f"{FIG}/{{table}}.csv", table=TABLES),
        identification_figure=f"{FIG}/identification.png",
        model=MODEL_INPUTS,
        claims=CLAIMS_FILE,
        code=code_files("drillstring.manuscript"),
    output:
        pdf=report(f"manuscript/build/{SIZE}/reproduction.pdf", category="Manuscript"),
        numbers=f"manuscript/build/{SIZE}/numbers.json",
    params:
        job=JOB,
        inputs=" ".join(shlex.quote(f"{role}={path}") for role, path in REPORT_INPUTS.items()),
    benchmark:
        f"{BENCH}/manuscript.tsv"
    resources:
        mem_mb=MEM_MB["manuscript"],
    log:
        f"logs/{SIZE}/manuscript.log",
    shell:
        "{params.job[py]} -m drillstring.manuscript --profile {params.job[profile]} --config {params.job[model]} "
        "--inputs {params.inputs} --numbers {output.numbers} --figures \"$(dirname {input.identification_figure})\" "
        "--source {input.source} "
        "--out {output.pdf} > {log} 2>&1"


# The browsable view of one run (drillstring.site).
rule site:
    input:
        "notebooks/index.yaml",
        expand(f"rendered/{SIZE}/{{nb}}.ipynb", nb=NOTEBOOKS),
        expand(f"{FIG}/{{fig}}.png", fig=FIGURES),
        f"{FIG}/identification.png",
        f"manuscript/build/{SIZE}/reproduction.pdf",
        f"manuscript/build/{SIZE}/numbers.json",
        code=code_files("drillstring.site"),
    output:
        f"site/{SIZE}/index.html",
    params:
        job=JOB,
    benchmark:
        f"{BENCH}/site.tsv"
    resources:
        mem_mb=MEM_MB["site"],
    log:
        f"logs/{SIZE}/site.log",
    shell:
        "{params.job[py]} -m drillstring.site --size {params.job[size]} --out site/{params.job[size]} > {log} 2>&1"


rule readme_figures:
    input:
        pngs=[f"figures/paper/{Path(f).name}" for f in README_FIGURES],
        numbers="manuscript/build/paper/numbers.json",
        code=code_files("drillstring.site"),
    output:
        README_FIGURES,
    params:
        job=JOB,
        pairs=" ".join(f"figures/paper/{Path(f).name}:{f}" for f in README_FIGURES),
    benchmark:
        f"{BENCH}/readme_figures.tsv"
    resources:
        mem_mb=MEM_MB["site"],
    log:
        f"logs/{SIZE}/readme_figures.log",
    shell:
        "{params.job[py]} -m drillstring.site --thumbnails {params.pairs} --pages . --numbers {input.numbers} "
        "> {log} 2>&1"
