# The paper where its numbers hold (docs/FIDELITY.md): for each run whose paper
# number pins a state, the solid fraction at which it gives that number between
# its walls at the profile's size, and the calibrated twin that runs there.
#
#   results/<profile>/calibration/<point>/...   the scan (study.smk's rules)
#   results/<profile>/calibration.json          phi, interval, fitted_to, from, points per run
#   results/<profile>-calibrated/scenes/<run>.json   the twin's scenes (never committed)

from scripts.granular_workflow import calibration as cpts  # noqa: E402

CALIBRATION = {}
STUDY_NEEDS_ORDER["calibration"] = {}
for _profile, _spec in config.get("calibration", {}).items():
    if _profile != base_profile(PROFILE) and not os.path.isdir(scene_dir(_profile)):
        continue  # another profile's, its scenes not at hand here
    _bases = profile_bases(_profile)
    try:
        CALIBRATION[_profile] = cpts.points(_spec, _bases)
    except cpts.CalibrationError as e:
        _config_error(f"calibration.{_profile}: {e}")
    for _pt in CALIBRATION[_profile]:
        STUDY_NEEDS_ORDER["calibration"][(_profile, _pt)] = cpts.needs_order(_spec, cpts.run_of(_pt))
STUDIES["calibration"] = CALIBRATION
TWINS = [t for t in PROFILES if "twin_of" in PROFILES[t]]

localrules:
    calibration,
    calibrated_scene,


rule calibration:
    input:
        summaries=lambda wc: [f"{RES}/{wc.profile}/calibration/{p}/summary.json" for p in CALIBRATION[wc.profile]],
        claims=f"{ROOT}/workflow/claims.yaml",
        script=f"{SCRIPTS}/calibrate.py",
        code=code("calibrate.py"),
    output:
        f"{RES}/{{profile}}/calibration.json",
    log:
        f"{RES}/{{profile}}/logs/calibration.log",
    params:
        spec=lambda wc: shlex.quote(json.dumps(config["calibration"][wc.profile], sort_keys=True)),
        runs=" ".join(RUNS),
    shell:
        f"{PY} {SCRIPTS}/calibrate.py --profile {{wildcards.profile}} --spec {{params.spec}} "
        "--claims {input.claims} --runs {params.runs} --out {output} {input.summaries} > {log} 2>&1"


rule calibrated_scene:
    input:
        base=lambda wc: scene_file(base_profile(wc.twin), wc.run),
        calibration=lambda wc: calibration_json(base_profile(wc.twin)),
    output:
        f"{RES}/{{twin}}/scenes/{{run}}.json",
    wildcard_constraints:
        twin="|".join(TWINS) or "no-twin",
        run="|".join(RUNS),
    log:
        f"{RES}/{{twin}}/logs/scenes/{{run}}.log",
    shell:
        f"{PY} {SCRIPTS}/scene_edit.py {{output}} --base {{input.base}} "
        "--take grains.solid_fraction={input.calibration}:runs.{wildcards.run}.phi > {log} 2>&1"
