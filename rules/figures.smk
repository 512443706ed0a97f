# The figure notebooks (the identification figure among them) and the tables.  Included from the
# Snakefile; rules/setup.smk declares what each figure reads (FIGURES); its notebook (notebook_of), the job
# (notebook_job) and the report caption (figure_caption) come from rules/common.smk.
#
# One rule draws every figure of the index: its notebook is the figure's own or its family's
# (notebooks/index.yaml, `family`), its inputs are exactly the files FIGURES declares for it, and
# its report entry takes the category (the chapter) and the caption from the index.  Each figure
# depends on the library files its notebook imports: restyling one family of figures reruns
# exactly those plots; editing a family notebook reruns its members.


rule figure:
    input:
        notebook=lambda wc: notebook_of(wc.fig),
        model=MODEL_INPUTS,
        claims=CLAIMS_FILE,
        data=lambda wc: list(FIGURES[wc.fig].values()),
        code=lambda wc: notebook_code_files(notebook_of(wc.fig)),
    output:
        png=report(
            f"{FIG}/{{fig}}.png",
            caption="../report/figure.rst",
            category=lambda wc: NOTEBOOK_INDEX[wc.fig]["chapter"],
        ),
        data=f"{FIG}/{{fig}}.json",
        notebook=f"rendered/{SIZE}/{{fig}}.ipynb",
    params:
        nb=NB,
        model_hash=MODEL.hash,
        profile_hash=PROFILE.hash,
        job=lambda wc: notebook_job(
            wc.fig, FIGURES[wc.fig], {"png": f"{FIG}/{wc.fig}.png", "data": f"{FIG}/{wc.fig}.json"}
        ),
        caption=figure_caption,
    wildcard_constraints:
        fig="|".join(re.escape(name) for name in FIGURES),
    benchmark:
        f"{BENCH}/figure/{{fig}}.tsv"
    resources:
        mem_mb=MEM_MB["figure"],
    log:
        f"logs/{SIZE}/{{fig}}.log",
    shell:
        RUN_NB


rule tables:
    input:
        notebook="notebooks/tables.py",
        model=MODEL_INPUTS,
        code=notebook_code_files("notebooks/tables.py"),
    output:
        expand(f"{FIG}/{{table}}.csv", table=TABLES),
        f"{FIG}/tables.json",
        notebook=f"rendered/{SIZE}/tables.ipynb",
    params:
        nb=NB,
        model_hash=MODEL.hash,
        profile_hash=PROFILE.hash,
        job=notebook_job(
            "tables", {}, {**{table: f"{FIG}/{table}.csv" for table in TABLES}, "data": f"{FIG}/tables.json"}
        ),
    benchmark:
        f"{BENCH}/tables.tsv"
    resources:
        mem_mb=MEM_MB["tables"],
    log:
        f"logs/{SIZE}/tables.log",
    shell:
        RUN_NB
