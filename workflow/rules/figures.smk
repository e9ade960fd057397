# Figures: one script per figure (workflow/scripts/figNN.py), PNG and PDF.
# Inputs come from FIGURES (figure_list.py), the paper's numbers from claims.yaml (granular_workflow.claims); every script is called the same way:
#   figNN.py --in FILE... --png OUT.png --pdf OUT.pdf

rule figure:
    input:
        data=_figure_rule_inputs,
        script=f"{SCRIPTS}/{{fig}}.py",
        code=lambda wc: code(f"{wc.fig}.py"),
    output:
        png=f"{RES}/{{profile}}/figures/{{fig}}.png",
        pdf=f"{RES}/{{profile}}/figures/{{fig}}.pdf",
    log:
        f"{RES}/{{profile}}/logs/figures/{{fig}}.log",
    wildcard_constraints:
        fig="|".join(FIGURES),
    shell:
        f"MPLBACKEND=Agg {PY} {{input.script}} --in {{input.data}} --png {{output.png}} --pdf {{output.pdf}} > {{log}} 2>&1"
