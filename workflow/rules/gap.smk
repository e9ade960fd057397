# Inside the gap and the rheology (docs/WORKFLOW.md):
#   results/<profile>/<run>/profiles.h5          every seed's profiles across z over its steady window
#   results/<profile>/figures/inside_gap.{png,pdf}
#   results/<profile>/rheology.csv               mu, I, phi_bulk of every run, calibration and fidelity point
#   results/<profile>/figures/rheology.{png,pdf}

localrules:
    profiles,
    inside_gap,
    rheology_collect,
    rheology,


rule profiles:
    input:
        unpack(_profiles_inputs),
        script=f"{SCRIPTS}/profiles.py",
        code=code("profiles.py"),
    output:
        f"{RES}/{{profile}}/{{run}}/profiles.h5",
    log:
        f"{RES}/{{profile}}/{{run}}/logs/profiles.log",
    wildcard_constraints:
        run="|".join(RUNS),
    params:
        orders=lambda wc, input: ("--orders " + " ".join(input.orders)) if input.orders else "",
    shell:
        f"{PY} {SCRIPTS}/profiles.py --runs {{input.runs}} {{params.orders}} --out {{output}} > {{log}} 2>&1"


rule inside_gap:
    input:
        data=lambda wc: [run_path(wc.profile, r, "profiles.h5") for r in RUNS],
        script=f"{SCRIPTS}/inside_gap.py",
        code=code("inside_gap.py"),
    output:
        png=f"{RES}/{{profile}}/figures/inside_gap.png",
        pdf=f"{RES}/{{profile}}/figures/inside_gap.pdf",
    log:
        f"{RES}/{{profile}}/logs/figures/inside_gap.log",
    shell:
        f"MPLBACKEND=Agg {PY} {{input.script}} --in {{input.data}} --png {{output.png}} --pdf {{output.pdf}} > {{log}} 2>&1"


rule rheology_collect:
    input:
        unpack(_rheology_inputs),
        script=f"{SCRIPTS}/rheology_collect.py",
        code=code("rheology_collect.py"),
    output:
        f"{RES}/{{profile}}/rheology.csv",
    log:
        f"{RES}/{{profile}}/logs/rheology.log",
    params:
        calibrated=lambda wc, input: ("--calibrated " + " ".join(input.calibrated)) if input.calibrated else "",
        summaries=lambda wc, input: ("--summaries " + " ".join(input.summaries)) if input.summaries else "",
    shell:
        f"{PY} {SCRIPTS}/rheology_collect.py --runs {{input.runs}} {{params.calibrated}} {{params.summaries}} "
        "--out {output} > {log} 2>&1"


rule rheology:
    input:
        data=f"{RES}/{{profile}}/rheology.csv",
        script=f"{SCRIPTS}/rheology.py",
        code=code("rheology.py"),
    output:
        png=f"{RES}/{{profile}}/figures/rheology.png",
        pdf=f"{RES}/{{profile}}/figures/rheology.pdf",
    log:
        f"{RES}/{{profile}}/logs/figures/rheology.log",
    shell:
        f"MPLBACKEND=Agg {PY} {{input.script}} --in {{input.data}} --png {{output.png}} --pdf {{output.pdf}} > {{log}} 2>&1"
