# Studies in one file (docs/WORKFLOW.md, "A study in one file"):
#
#   snakemake --cores 2 study --config study=example     # config/studies/example.yaml
#
# and the profile's scan (config/studies/scan-<profile>.yaml, part of the
# default target: every claim along the solid fraction, docs/WORKFLOW.md).
# Their points run through study.smk's rules, one folder a point, under
# results/<profile>/studies/<name>/<point>/; a point whose scene (but for its
# name) and seed a fidelity or calibration point of the profile already has
# is that run and is not run again.
#
#   results/<profile>/studies/<name>/summary.csv        one row a point and seed
#   results/<profile>/studies/<name>/figures/<m>.png    each plotted measure against each varied key
#   results/<profile>/studies/<name>/study.html         the page
#   results/<profile>/{scan.csv,windows.json,scan.json,states.csv}, figures/{scan_map,states}.png: the scan

from scripts.granular_workflow import study_file  # noqa: E402

STUDY_NAME = None  # the study of --config study=NAME
try:
    if config.get("study"):
        STUDY_NAME = load_study_file(config["study"]).name
    if scan_name(base_profile(PROFILE)):
        load_study_file(scan_name(base_profile(PROFILE)))
except study_file.StudyError as e:
    # One line and exit status 2, nothing run: Snakemake would wrap a SystemExit in a traceback.
    print(e, file=sys.stderr, flush=True)
    os._exit(2)
SHARED_RUNS.update(share_runs())  # every study's points that are the same run share one


wildcard_constraints:
    name="|".join(STUDY_FILES) or "no-study",


localrules:
    study,
    study_table,
    study_figure,
    study_page,
    scan,
    scan_figures,


if STUDY_NAME:

    rule study:
        input:
            study_targets(STUDY_NAME),

else:

    rule study:
        log:
            f"{RES}/logs/study.log",
        shell:
            "echo 'snakemake study: expected --config study=<name>, a file config/studies/<name>.yaml' >&2; exit 2"


rule study_table:
    input:
        data=lambda wc: study_point_files(wc.name),
        study=lambda wc: STUDY_FILES[wc.name].file,
        claims=f"{ROOT}/workflow/claims.yaml",
        script=f"{SCRIPTS}/study_table.py",
        code=code("study_table.py"),
    output:
        f"{RES}/{{profile}}/studies/{{name}}/summary.csv",
    params:
        points=lambda wc: shlex.quote(json.dumps(study_manifest(wc.name))),
    log:
        f"{RES}/{{profile}}/studies/{{name}}/logs/summary.log",
    shell:
        f"{PY} {{input.script}} --study {{input.study}} --points {{params.points}} --out {{output}} > {{log}} 2>&1"


rule study_figure:
    input:
        table=f"{RES}/{{profile}}/studies/{{name}}/summary.csv",
        study=lambda wc: STUDY_FILES[wc.name].file,
        script=f"{SCRIPTS}/study_figure.py",
        code=code("study_figure.py"),
    output:
        f"{RES}/{{profile}}/studies/{{name}}/figures/{{measure}}.png",
    log:
        f"{RES}/{{profile}}/studies/{{name}}/logs/figure-{{measure}}.log",
    shell:
        f"MPLBACKEND=Agg {PY} {{input.script}} --study {{input.study}} --in {{input.table}} "
        "--measure {wildcards.measure} --png {output} > {log} 2>&1"


rule study_page:
    input:
        table=f"{RES}/{{profile}}/studies/{{name}}/summary.csv",
        figures=lambda wc: [f"{study_dir(wc.name)}/figures/{m}.png" for m in STUDY_FILES[wc.name].plot],
        study=lambda wc: STUDY_FILES[wc.name].file,
        script=f"{SCRIPTS}/study_page.py",
        code=code("study_page.py"),
    output:
        f"{RES}/{{profile}}/studies/{{name}}/study.html",
    log:
        f"{RES}/{{profile}}/studies/{{name}}/logs/page.log",
    shell:
        f"{PY} {{input.script}} --study {{input.study}} --in {{input.table}} "
        f"--figures {RES}/{{wildcards.profile}}/studies/{{wildcards.name}}/figures --out {{output}} > {{log}} 2>&1"


rule scan:
    input:
        data=lambda wc: study_point_files(scan_name(wc.profile)),
        study=lambda wc: STUDY_FILES[scan_name(wc.profile)].file,
        calibration=lambda wc: calibration_json(wc.profile),
        claims=f"{ROOT}/workflow/claims.yaml",
        script=f"{SCRIPTS}/scan.py",
        code=code("scan.py"),
    output:
        table=f"{RES}/{{profile}}/scan.csv",
        windows=f"{RES}/{{profile}}/windows.json",
        details=f"{RES}/{{profile}}/scan.json",
        states=f"{RES}/{{profile}}/states.csv",
    params:
        points=lambda wc: shlex.quote(json.dumps(study_manifest(scan_name(wc.profile)))),
        scenes=lambda wc: scene_dir(wc.profile),
    log:
        f"{RES}/{{profile}}/logs/scan.log",
    shell:
        f"{PY} {{input.script}} --points {{params.points}} --calibration {{input.calibration}} "
        "--scenes {params.scenes} --table {output.table} --windows {output.windows} --details {output.details} "
        "--states {output.states} "
        "> {log} 2>&1"


rule scan_figures:
    input:
        table=f"{RES}/{{profile}}/scan.csv",
        details=f"{RES}/{{profile}}/scan.json",
        states=f"{RES}/{{profile}}/states.csv",
        script=f"{SCRIPTS}/scan_figures.py",
        code=code("scan_figures.py"),
    output:
        scan_map=f"{RES}/{{profile}}/figures/scan_map.png",
        states=f"{RES}/{{profile}}/figures/states.png",
    log:
        f"{RES}/{{profile}}/logs/scan_figures.log",
    shell:
        f"MPLBACKEND=Agg {PY} {{input.script}} --details {{input.details}} --states {{input.states}} "
        "--scan-map {output.scan_map} --states-png {output.states} > {log} 2>&1"
