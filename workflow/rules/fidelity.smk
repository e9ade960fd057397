# Why our stresses differ from the paper's (docs/FIDELITY.md):
# `snakemake --cores 2 fidelity --config profile=paper`.
#
# The runs of fidelity.<profile> (config.yaml), for every profile whose scenes
# are at hand, are derived when the workflow is parsed (granular_workflow/fidelity.py) and
# run by study.smk's rules: Lees-Edwards shear against kinetic theory,
# the paper's collision laws in Lees-Edwards and between walls over a scan of
# solid fractions, and the paper's runs under the readings of what it left open:
#
#   results/<profile>/fidelity/<point>/{scene.json,init.h5,run.h5,order.h5,summary.json}
#   results/<profile>/fidelity/fidelity.json      every summary, and the theory's values
#   results/<profile>/figures/fidelity_*.{png,pdf}, results/<profile>/fidelity/fidelity.md

from scripts.granular_workflow import fidelity as fpts, fidelity_report  # noqa: E402

FIDELITY = {}
for _profile, _spec in config.get("fidelity", {}).items():
    if _profile not in PROFILES:
        _config_error(f"fidelity.{_profile}: not one of the profiles defined under 'profiles'")
    if _profile != PROFILE and not os.path.isdir(scene_dir(_profile)):  # another profile's, not at hand here
        continue
    _bases = profile_bases(_profile)
    try:
        FIDELITY[_profile] = fpts.points(_spec, _bases)
    except fpts.FidelityError as e:
        raise ConfigError(str(e))
STUDIES["fidelity"] = FIDELITY

FIDELITY_FIGURES = tuple(fidelity_report.CAPTIONS)

localrules:
    fidelity,
    fidelity_collect,
    fidelity_figures,


rule fidelity:
    input:
        fidelity_targets(PROFILE),


rule fidelity_collect:
    input:
        summaries=lambda w: [f"{_fdir(w.profile)}/{p}/summary.json" for p in FIDELITY[w.profile]],
        script=f"{SCRIPTS}/fidelity_collect.py",
        code=code("fidelity_collect.py"),
    output:
        f"{RES}/{{profile}}/fidelity/fidelity.json",
    params:
        claims=os.path.join(ROOT, "workflow", "claims.yaml"),
        peer=os.path.join(ROOT, "config", "peers", "dynamo.json"),
    log:
        f"{RES}/{{profile}}/logs/fidelity_collect.log",
    shell:
        f"{PY} {{input.script}} --claims {{params.claims}} --peer {{params.peer}} "
        "--out {output} {input.summaries} > {log} 2>&1"


rule fidelity_figures:
    input:
        data=f"{RES}/{{profile}}/fidelity/fidelity.json",
        script=f"{SCRIPTS}/fidelity_figures.py",
        code=code("fidelity_figures.py"),
    output:
        md=f"{RES}/{{profile}}/fidelity/fidelity.md",
        figs=[f"{RES}/{{profile}}/figures/{n}.{x}" for n in FIDELITY_FIGURES for x in ("png", "pdf")],
    params:
        figdir=f"{RES}/{{profile}}/figures",
    log:
        f"{RES}/{{profile}}/logs/fidelity_figures.log",
    shell:
        f"MPLBACKEND=Agg {PY} {{input.script}} {{input.data}} --figures {{params.figdir}} --table {{output.md}} "
        "> {log} 2>&1"
