# A study in one file (docs/WORKFLOW.md, "A study in one file"):
#
#   snakemake --cores 2 study --config study=example     # config/studies/example.yaml
#
# Its points run through study.smk's rules, one folder a point, under
# results/<profile>/studies/<name>/<point>/; a point whose scene (but for its
# name) and seed a fidelity or calibration point of the profile already has,
# with the measurements the study needs, is that run and is not run again.
#
#   results/<profile>/studies/<name>/summary.csv        one row a point and seed
#   results/<profile>/studies/<name>/figures/<m>.png    each plotted measure against each varied key
#   results/<profile>/studies/<name>/study.html         the page

from scripts.granular_workflow import study_file  # noqa: E402

USER_STUDY = None
if config.get("study"):
    try:
        USER_STUDY = load_user_study(config["study"])
    except study_file.StudyError as e:
        # One line and exit status 2, nothing run: Snakemake would wrap a SystemExit in a traceback.
        print(e, file=sys.stderr, flush=True)
        os._exit(2)


if USER_STUDY:
    _SD = user_study_dir()

    localrules:
        study,
        study_table,
        study_figures,
        study_page,

    rule study:
        input:
            f"{_SD}/summary.csv",
            f"{_SD}/study.html",

    rule study_table:
        input:
            data=user_study_point_files(),
            study=USER_STUDY.file,
            claims=f"{ROOT}/workflow/claims.yaml",
            script=f"{SCRIPTS}/study_table.py",
            code=code("study_table.py"),
        output:
            f"{_SD}/summary.csv",
        params:
            points=shlex.quote(json.dumps(user_study_manifest())),
        log:
            f"{_SD}/logs/summary.log",
        shell:
            f"{PY} {{input.script}} --study {{input.study}} --points {{params.points}} --out {{output}} > {{log}} 2>&1"

    rule study_figures:
        input:
            table=f"{_SD}/summary.csv",
            study=USER_STUDY.file,
            script=f"{SCRIPTS}/study_figures.py",
            code=code("study_figures.py"),
        output:
            user_study_figures(),
        log:
            f"{_SD}/logs/figures.log",
        shell:
            f"MPLBACKEND=Agg {PY} {{input.script}} --study {{input.study}} --in {{input.table}} "
            f"--figures {_SD}/figures > {{log}} 2>&1"

    rule study_page:
        input:
            table=f"{_SD}/summary.csv",
            figures=user_study_figures(),
            study=USER_STUDY.file,
            script=f"{SCRIPTS}/study_page.py",
            code=code("study_page.py"),
        output:
            f"{_SD}/study.html",
        log:
            f"{_SD}/logs/page.log",
        shell:
            f"{PY} {{input.script}} --study {{input.study}} --in {{input.table}} --figures {_SD}/figures "
            "--out {output} > {log} 2>&1"
else:

    rule study:
        log:
            f"{RES}/logs/study.log",
        shell:
            "echo 'snakemake study: expected --config study=<name>, a file config/studies/<name>.yaml' >&2; exit 2"
