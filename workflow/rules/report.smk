# The report: every figure embedded, run E's movie, the paper's numbers beside ours, run costs, provenance.
# report.py gathers the data, granular_workflow.claims judges the claims, the templates of
# workflow/report/ (granular_workflow.templates) render the page and calibrated.md.

rule report:
    input:
        figures=lambda wc: all_figures(wc.profile),
        gap=lambda wc: gap_targets(wc.profile),
        data=lambda wc: analysis_outputs(wc.profile),
        benchmarks=lambda wc: benchmark_files(wc.profile),
        scenes=lambda wc: [scene_file(wc.profile, r) for r in RUNS],
        script=f"{SCRIPTS}/report.py",
        code=code("report.py"),
        claims=f"{ROOT}/workflow/claims.yaml",
        tradeoff=lambda wc: tradeoff_in_report(wc.profile),
        fidelity=lambda wc: fidelity_targets(wc.profile),
        twin=lambda wc: twin_inputs(wc.profile),
        movies=lambda wc: report_movies(wc.profile),
        scan=lambda wc: scan_targets(wc.profile),
    output:
        html=f"{RES}/{{profile}}/report.html",
        markdown=f"{RES}/{{profile}}/calibrated.md",
    log:
        f"{RES}/{{profile}}/logs/report.log",
    params:
        runs=" ".join(RUNS),
        root=f"{RES}/{{profile}}",
        description=lambda wc: shlex.quote(PROFILES[wc.profile].get("description", "")),
        scenes=lambda wc: scene_dir(wc.profile),
        tradeoff=lambda wc: (f"--tradeoff {RES}/{wc.profile}/tradeoff.h5 {CI_SCENES_FLAG}"
                             if tradeoff_in_report(wc.profile) else ""),
        fidelity=lambda wc: f"--fidelity {RES}/{wc.profile}/fidelity" if fidelity_targets(wc.profile) else "",
        seeds=lambda wc: ("--seeds " + " ".join(map(str, all_extra_seeds(wc.profile)))
                          if all_extra_seeds(wc.profile) else ""),
        twin=lambda wc: twin_flags(wc.profile),
        movie=lambda wc: f"--movie-run {REPORT_MOVIE_RUN}" if report_movies(wc.profile) else "",
        scan=lambda wc: f"--scan {RES}/{wc.profile}/scan.json" if scan_targets(wc.profile) else "",
    shell:
        f"MPLBACKEND=Agg {PY} {{input.script}} --profile {{wildcards.profile}} --description {{params.description}} "
        "--root {params.root} "
        "--runs {params.runs} --claims {input.claims} --scenes {params.scenes} {params.tradeoff} {params.fidelity} {params.seeds} {params.twin} {params.movie} {params.scan} --out {output.html} --markdown {output.markdown} > {log} 2>&1"
