# The derived runs of a study, one folder a point:
#   results/<profile>/<study>/<point>/{scene.json,init.h5,run.h5,order.h5,summary.json}
# STUDIES[study][profile][point] is the point's scene, derived when the workflow
# is parsed: the fidelity study's (fidelity.smk), the calibration's
# (calibration.smk) and a study file's (studies.smk, study "studies/<name>").
# A point named <family>-<run>-... derives from the profile's scene of that
# run, a study file's point from its base; theory points from none.

STUDY_NEEDS_ORDER = {}  # study -> (profile, point) -> whether the summary reads order.h5


wildcard_constraints:
    point="[A-Za-z0-9_.+-]+",
    study="fidelity|calibration|studies/[A-Za-z0-9_-]+",


localrules:
    study_scene,


# The derived scene is a parameter too: a changed config or base scene reruns the point.
rule study_scene:
    input:
        _study_base_scene,
    output:
        f"{RES}/{{profile}}/{{study}}/{{point}}/scene.json",
    params:
        scene=lambda wc: json.dumps(study_point(wc), sort_keys=True),
    log:
        f"{RES}/{{profile}}/{{study}}/{{point}}/scene.log",
    shell:
        f"{PY} {SCRIPTS}/scene_edit.py {{output}} --scene {{params.scene:q}} > {{log}} 2>&1"


rule study_initialise:
    input:
        scene=f"{RES}/{{profile}}/{{study}}/{{point}}/scene.json",
    output:
        f"{RES}/{{profile}}/{{study}}/{{point}}/init.h5",
    log:
        f"{RES}/{{profile}}/{{study}}/{{point}}/initialise.log",
    params:
        prog=prog("initialise"),
    shell:
        INITIALISE_SHELL


rule study_shear:
    input:
        scene=f"{RES}/{{profile}}/{{study}}/{{point}}/scene.json",
        init=f"{RES}/{{profile}}/{{study}}/{{point}}/init.h5",
    output:
        f"{RES}/{{profile}}/{{study}}/{{point}}/run.h5",
    log:
        f"{RES}/{{profile}}/{{study}}/{{point}}/shear.log",
    params:
        prog=prog("shear"),
    shell:
        SHEAR_SHELL


rule study_order:
    input:
        scene=f"{RES}/{{profile}}/{{study}}/{{point}}/scene.json",
        run=f"{RES}/{{profile}}/{{study}}/{{point}}/run.h5",
    output:
        f"{RES}/{{profile}}/{{study}}/{{point}}/order.h5",
    log:
        f"{RES}/{{profile}}/{{study}}/{{point}}/order.log",
    params:
        prog=prog("measure-order"),
    shell:
        "{params.prog} --config {input.scene} --in {input.run} --out {output} > {log} 2>&1"


rule study_gr:
    input:
        scene=f"{RES}/{{profile}}/{{study}}/{{point}}/scene.json",
        run=f"{RES}/{{profile}}/{{study}}/{{point}}/run.h5",
    output:
        f"{RES}/{{profile}}/{{study}}/{{point}}/gr.h5",
    log:
        f"{RES}/{{profile}}/{{study}}/{{point}}/gr.log",
    params:
        prog=prog("measure-gr"),
    shell:
        "{params.prog} --config {input.scene} --in {input.run} --out {output} > {log} 2>&1"


rule study_spectra:
    input:
        scene=f"{RES}/{{profile}}/{{study}}/{{point}}/scene.json",
        run=f"{RES}/{{profile}}/{{study}}/{{point}}/run.h5",
    output:
        f"{RES}/{{profile}}/{{study}}/{{point}}/spectra.h5",
    log:
        f"{RES}/{{profile}}/{{study}}/{{point}}/spectra.log",
    params:
        prog=prog("spectra"),
    shell:
        "{params.prog} --config {input.scene} --in {input.run} --out {output} > {log} 2>&1"


rule study_summary:
    input:
        data=_summary_inputs,
        script=f"{SCRIPTS}/study_summary.py",
        code=code("study_summary.py"),
    output:
        f"{RES}/{{profile}}/{{study}}/{{point}}/summary.json",
    log:
        f"{RES}/{{profile}}/{{study}}/{{point}}/summary.log",
    shell:
        f"{PY} {{input.script}} {{input.data}} {{output}} > {{log}} 2>&1"
