# Speed against accuracy (issue 6): `snakemake --cores 2 tradeoff`.
#
# For each run of tradeoff.<profile>.runs (B, E), derived scenes turn one knob
# of the profile's scene (size, t*, transient, sample interval, tc, seed);
# each is packed, sheared and measured like a paper run, then compared with
# the sweep's reference (the largest and longest run):
#
#   results/<profile>/tradeoff/<run>/init/<L..-s..>/{scene.json,init.h5}   one packing per size and seed
#   results/<profile>/tradeoff/<run>/sim/<L.._T.._dt.._tc..-s..>/{scene.json,run.h5,order.h5}
#   results/<profile>/tradeoff/<run>/sim/<...>/w<transient>/{scene.json,spectra.h5}
#   results/<profile>/tradeoff.h5, tradeoff.html, figures/tradeoff_<run>.{png,pdf}
#
# The points are computed when the workflow is parsed (tradeoff_points.py),
# so a sweep that cannot work stops before any job.

from scripts.granular_workflow import tradeoff as tp  # noqa: E402

TRADEOFF = config.get("tradeoff", {})
TRADEOFF_RUNS = ("B", "E")
# --config tradeoff_runs=B sweeps only B (a comma-separated list, or a YAML list).
_only = config.get("tradeoff_runs", list(TRADEOFF_RUNS))
TRADEOFF_ONLY = _only.split(",") if isinstance(_only, str) else list(_only)

# SWEEPS[profile][run] = [Point, ...], the reference first.
SWEEPS = {}
for _profile, _spec in TRADEOFF.items():
    if _profile not in PROFILES:
        _config_error(f"tradeoff.{_profile}: not one of the profiles defined under 'profiles'")
    for _run, _rs in _spec.get("runs", {}).items():
        if _run not in TRADEOFF_RUNS:
            _config_error(f"tradeoff.{_profile}.runs.{_run}: the sweep covers runs {', '.join(TRADEOFF_RUNS)}")
        if _run not in TRADEOFF_ONLY:
            continue
        _path = scene_file(_profile, _run)
        if not os.path.exists(_path):
            if _profile == PROFILE:
                _config_error(f"tradeoff.{_profile}.runs.{_run}: no base scene {_path}")
            continue
        try:
            _pts = tp.points(_profile, _run, _rs, _load_scene(_path))
            tp.check_reference(_profile, _run, _pts)
        except tp.SweepError as e:
            raise ConfigError(str(e))
        SWEEPS.setdefault(_profile, {})[_run] = _pts


# The ci profile's scenes, so the report can say what its reduced runs are good for.
CI_SCENES_FLAG = f"--ci-scenes {scene_dir('ci')}" if "ci" in PROFILES else ""


wildcard_constraints:
    trun="|".join(TRADEOFF_RUNS),
    init_id=r"L[0-9.e-]+-s[0-9]+",
    sim_id=r"L[0-9.e-]+_T[0-9.e-]+_dt[0-9.e-]+_tc[0-9.e-]+-s[0-9]+|L[0-9.e-]+_T[0-9.e-]+_dt[0-9.e-]+_tcnone-s[0-9]+",
    win=r"[0-9.e-]+",


rule tradeoff:
    input:
        tradeoff_targets(PROFILE),


# Each stage job first writes its derived scene (the base scene of the profile
# with the point's knobs, tradeoff_points.py), then runs the stage on it: one
# job, not two (a Snakemake job costs about a second here).
MAKE_SCENE = f"{PY} {{input.script}} --base {{input.base}} --out {{output.scene}}"


# One packing serves every t*, sample and tc of its size and seed.
rule tradeoff_initialise:
    input:
        base=_tradeoff_base_scene,
        script=f"{SCRIPTS}/tradeoff_points.py",
        code=code("tradeoff_points.py"),
    output:
        scene=f"{RES}/{{profile}}/tradeoff/{{trun}}/init/{{init_id}}/scene.json",
        init=f"{RES}/{{profile}}/tradeoff/{{trun}}/init/{{init_id}}/init.h5",
        cpu=f"{RES}/{{profile}}/tradeoff/{{trun}}/init/{{init_id}}/cpu_seconds.txt",
    log:
        f"{RES}/{{profile}}/tradeoff/{{trun}}/init/{{init_id}}/logs/initialise.log",
    benchmark:
        f"{RES}/{{profile}}/tradeoff/{{trun}}/init/{{init_id}}/benchmarks/initialise.tsv"
    params:
        prog=prog("initialise"),
        sim=_packing_id,
    resources:
        runtime=lambda wc: 240 if _paper(wc) else 20,
        mem_mb=2000,
    shell:
        # bash's `time` counts every CPU second of the stage (the benchmark file
        # samples it every 0.5 s, then every 30 s, and misses the tail).
        f"{MAKE_SCENE} --sim {{params.sim}} --packing\n"
        "TIMEFORMAT='%U %S'\n"
        "{{ time {params.prog} --config {output.scene} --out {output.init} > {log} 2>&1 ; }} 2> {output.cpu}"


rule tradeoff_shear:
    input:
        base=_tradeoff_base_scene,
        script=f"{SCRIPTS}/tradeoff_points.py",
        code=code("tradeoff_points.py"),
        init=_init_of,
    output:
        scene=f"{RES}/{{profile}}/tradeoff/{{trun}}/sim/{{sim_id}}/scene.json",
        run=f"{RES}/{{profile}}/tradeoff/{{trun}}/sim/{{sim_id}}/run.h5",
    log:
        f"{RES}/{{profile}}/tradeoff/{{trun}}/sim/{{sim_id}}/logs/shear.log",
    benchmark:
        f"{RES}/{{profile}}/tradeoff/{{trun}}/sim/{{sim_id}}/benchmarks/shear.tsv"
    params:
        prog=prog("shear"),
        transient=_run_transient,
    resources:
        runtime=lambda wc: 24 * 60 if _paper(wc) else 30,
        mem_mb=lambda wc: 8000 if _paper(wc) else 2000,
    shell:
        f"{MAKE_SCENE} --sim {{wildcards.sim_id}} --transient {{params.transient}}\n"
        f"{shear_shell('{output.scene}', '{output.run}')}"


rule tradeoff_spectra:
    input:
        base=_tradeoff_base_scene,
        script=f"{SCRIPTS}/tradeoff_points.py",
        code=code("tradeoff_points.py"),
        run=f"{RES}/{{profile}}/tradeoff/{{trun}}/sim/{{sim_id}}/run.h5",
    output:
        scene=f"{RES}/{{profile}}/tradeoff/{{trun}}/sim/{{sim_id}}/w{{win}}/scene.json",
        spectra=f"{RES}/{{profile}}/tradeoff/{{trun}}/sim/{{sim_id}}/w{{win}}/spectra.h5",
    log:
        f"{RES}/{{profile}}/tradeoff/{{trun}}/sim/{{sim_id}}/w{{win}}/logs/spectra.log",
    params:
        prog=prog("spectra"),
    shell:
        f"{MAKE_SCENE} --sim {{wildcards.sim_id}} --transient {{wildcards.win}} && "
        "{params.prog} --config {output.scene} --in {input.run} --out {output.spectra} > {log} 2>&1"


rule tradeoff_order:
    input:
        scene=f"{RES}/{{profile}}/tradeoff/{{trun}}/sim/{{sim_id}}/scene.json",
        run=f"{RES}/{{profile}}/tradeoff/{{trun}}/sim/{{sim_id}}/run.h5",
    output:
        f"{RES}/{{profile}}/tradeoff/{{trun}}/sim/{{sim_id}}/order.h5",
    log:
        f"{RES}/{{profile}}/tradeoff/{{trun}}/sim/{{sim_id}}/logs/order.log",
    params:
        prog=prog("measure-order"),
    resources:
        mem_mb=8000,
    shell:
        "{params.prog} --config {input.scene} --in {input.run} --out {output} > {log} 2>&1"


rule tradeoff_manifest:
    output:
        f"{RES}/{{profile}}/tradeoff/manifest.json",
    log:
        f"{RES}/{{profile}}/logs/tradeoff_manifest.log",
    params:
        sweep=lambda wc: json.dumps(_manifest(wc.profile), sort_keys=True),
    shell:
        f"{PY} {SCRIPTS}/tradeoff_points.py --manifest {{params.sweep:q}} --out {{output}} > {{log}} 2>&1"


rule tradeoff_collect:
    input:
        manifest=f"{RES}/{{profile}}/tradeoff/manifest.json",
        data=lambda wc: tradeoff_inputs(wc.profile),
        script=f"{SCRIPTS}/tradeoff_collect.py",
        code=code("tradeoff_collect.py"),
    output:
        f"{RES}/{{profile}}/tradeoff.h5",
    log:
        f"{RES}/{{profile}}/logs/tradeoff_collect.log",
    shell:
        f"{PY} {{input.script}} --manifest {{input.manifest}} --out {{output}} > {{log}} 2>&1"


rule tradeoff_figure:
    input:
        data=f"{RES}/{{profile}}/tradeoff.h5",
        script=f"{SCRIPTS}/tradeoff_figure.py",
        code=code("tradeoff_figure.py"),
    output:
        png=f"{RES}/{{profile}}/figures/tradeoff_{{trun}}.png",
        pdf=f"{RES}/{{profile}}/figures/tradeoff_{{trun}}.pdf",
    log:
        f"{RES}/{{profile}}/logs/figures/tradeoff_{{trun}}.log",
    shell:
        f"MPLBACKEND=Agg {PY} {{input.script}} --in {{input.data}} --run {{wildcards.trun}} "
        "--png {output.png} --pdf {output.pdf} > {log} 2>&1"


rule tradeoff_page:
    input:
        data=f"{RES}/{{profile}}/tradeoff.h5",
        figures=lambda wc: tradeoff_figures(wc.profile),
        script=f"{SCRIPTS}/tradeoff_report.py",
        code=code("tradeoff_report.py"),
    output:
        f"{RES}/{{profile}}/tradeoff.html",
    log:
        f"{RES}/{{profile}}/logs/tradeoff_page.log",
    params:
        ci=CI_SCENES_FLAG,
    shell:
        f"{PY} {{input.script}} --in {{input.data}} --figures {RES}/{{wildcards.profile}}/figures "
        "--profile {wildcards.profile} {params.ci} --out {output} > {log} 2>&1"


localrules:
    tradeoff,
    tradeoff_manifest,
    tradeoff_collect,
    tradeoff_figure,
    tradeoff_page,
