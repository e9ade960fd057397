# The derived runs of a study, one folder a point:
#   results/<profile>/<study>/<point>/{scene.json,init.h5,run.h5,order.h5,summary.json}
# STUDIES[study][profile][point] is the point's scene, derived when the workflow
# is parsed: the fidelity study's (fidelity.smk) and the calibration's
# (calibration.smk). A point named <family>-<run>-... derives from the
# profile's scene of that run; theory points from none.

STUDY_NEEDS_ORDER = {}  # study -> (profile, point) -> whether the summary reads order.h5


wildcard_constraints:
    point="[A-Za-z0-9_.+-]+",
    study="fidelity|calibration",


localrules:
    study_scene,


def study_point(wc):
    return STUDIES[wc.study][wc.profile][wc.point]


def _base_scene(wildcards):
    """The profile's scene a point derives from (theory points derive from none)."""
    family, rest = wildcards.point.split("-", 1)
    run = rest.split("-", 1)[0]
    return [scene_file(wildcards.profile, run)] if family != "theory" else []


# The derived scene is a parameter too: a changed config or base scene reruns the point.
rule study_scene:
    input:
        _base_scene,
    output:
        f"{RES}/{{profile}}/{{study}}/{{point}}/scene.json",
    params:
        scene=lambda wc: json.dumps(study_point(wc), sort_keys=True),
    shell:
        f"{PY} {SCRIPTS}/scene_edit.py {{output}} --scene {{params.scene:q}}"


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


def _summary_inputs(wc):
    """run.h5, and order.h5 for a point between walls (the crystalline fraction), unless its study says not."""
    d = f"{RES}/{wc.profile}/{wc.study}/{wc.point}"
    couette = study_point(wc)["geometry"]["kind"] == "couette"
    wants = STUDY_NEEDS_ORDER.get(wc.study, {}).get((wc.profile, wc.point), True)
    return [f"{d}/run.h5"] + ([f"{d}/order.h5"] if couette and wants else [])


rule study_summary:
    input:
        _summary_inputs,
    output:
        f"{RES}/{{profile}}/{{study}}/{{point}}/summary.json",
    shell:
        f"{PY} {SCRIPTS}/fidelity_summary.py {{input}} {{output}}"
