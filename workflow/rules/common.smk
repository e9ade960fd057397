# Shared helpers: configuration checks, paths, which run feeds which figure.

import ast
import glob
import json
import shlex

PY = sys.executable  # the interpreter running snakemake (Debian: /usr/bin/python3)
SCRIPTS = os.path.join(ROOT, "workflow", "scripts")
PACKAGE = os.path.join(SCRIPTS, "granular_workflow")  # the rules import it as scripts.granular_workflow
RES = config["results"].rstrip("/")
BIN = config["bin"].rstrip("/")
PROFILES = config["profiles"]
RUNS = config["runs"]
PROFILE = config["profile"]
STAGES = ("gr", "order", "spectra")
STUDIES = {}  # study -> profile -> point -> scene (study.smk)


# A rule's code: every module of the package its script imports, directly or through another
# module, and the data those modules read (claims.yaml; every file of workflow/report/, the
# templates and stylesheet that `templates` renders). Found from the imports themselves and the
# folder's listing, so a rule's inputs cannot drift from its code: a changed module or template
# reruns exactly the jobs whose scripts use it.
MODULE_DATA = {
    "claims": [os.path.join(ROOT, "workflow", "claims.yaml")],
    "templates": sorted(glob.glob(os.path.join(ROOT, "workflow", "report", "*"))),
}


def _package_imports(path):
    """The package's modules a file imports: `from granular_workflow import a, b`,
    `from granular_workflow.a import x`, and within the package `from . import a`, `from .a import x`."""
    names = set()
    for node in ast.walk(ast.parse(open(path).read(), path)):
        if not isinstance(node, ast.ImportFrom):
            continue
        name = node.module or ""
        if node.level == 1 and name:
            names.add(name)
        elif node.level == 1 or name == "granular_workflow":
            names |= {a.name for a in node.names}
        elif name.startswith("granular_workflow."):
            names.add(name.split(".")[1])
    return {n for n in names if os.path.exists(os.path.join(PACKAGE, f"{n}.py"))}


def code(script):
    """The package modules (and their data) that workflow/scripts/<script> runs."""
    seen, todo = {"__init__"}, _package_imports(os.path.join(SCRIPTS, script))
    while todo:
        m = todo.pop()
        if m not in seen:
            seen.add(m)
            todo |= _package_imports(os.path.join(PACKAGE, f"{m}.py"))
    data = [d for m in sorted(seen) for d in MODULE_DATA.get(m, [])]
    return sorted(os.path.join(PACKAGE, f"{m}.py") for m in seen) + data


class ConfigError(ValueError):
    pass


def _config_error(msg):
    raise ConfigError(f"config/config.yaml: {msg}")


# A calibrated twin, <profile>-calibrated, of every profile with a calibration
# (calibration.smk): the same runs, each scene its base's with the solid fraction
# of results/<profile>/calibration.json, generated under results/<twin>/scenes.
TWIN_SUFFIX = "-calibrated"
for _p in config.get("calibration", {}):
    if _p not in PROFILES:
        _config_error(f"calibration.{_p}: not one of the profiles defined under 'profiles'")
    if f"{_p}{TWIN_SUFFIX}" in PROFILES:
        _config_error(f"profiles.{_p}{TWIN_SUFFIX}: the calibrated twin of '{_p}' is generated, not configured")
    PROFILES[f"{_p}{TWIN_SUFFIX}"] = {
        "scenes": f"{RES}/{_p}{TWIN_SUFFIX}/scenes",
        "twin_of": _p,
        "description": f"the {_p} profile's runs, each at the solid fraction at which it gives the paper's number "
        f"(results/{_p}/calibration.json).",
    }


def base_profile(profile):
    """The profile a twin is calibrated from; a profile that is no twin is its own."""
    return PROFILES[profile].get("twin_of", profile)


def twin_profile(profile):
    """The calibrated twin of a profile, or None."""
    t = f"{profile}{TWIN_SUFFIX}"
    return t if PROFILES.get(t, {}).get("twin_of") == profile else None


if PROFILE not in PROFILES:
    _config_error(
        f"profile '{PROFILE}' is not one of the profiles defined under 'profiles': {', '.join(sorted(PROFILES))}"
    )


def scene_dir(profile):
    return PROFILES[profile]["scenes"].rstrip("/")


def scene_file(profile, run):
    return f"{scene_dir(profile)}/{run}.json"


# Every run of the chosen profile must have its scene file, and the scene must
# satisfy config/scene.schema.json: refuse now, with the file and key, rather
# than after an hour of simulation.
def _check_scenes(profile):
    from scripts.granular_workflow import scene_schema

    with open(os.path.join(ROOT, "config", "scene.schema.json")) as f:
        schema = json.load(f)
    for run in RUNS:
        path = scene_file(profile, run)
        if not os.path.exists(path):
            _config_error(
                f"profiles.{profile}.scenes = '{scene_dir(profile)}' has no scene '{run}.json' "
                f"for run '{run}' (listed under 'runs')"
            )
        try:
            with open(path) as f:
                scene = json.load(f)
        except json.JSONDecodeError as e:
            raise ConfigError(f"{path}: not valid JSON: {e}")
        error = scene_schema.first_error(scene, schema)
        if error:
            raise ConfigError(f"{path}: {error[0]}: {error[1]} (config/scene.schema.json)")
        if scene.get("name") != run:
            raise ConfigError(f"{path}: /name is '{scene.get('name')}', expected '{run}' (the file's run)")


_check_scenes(base_profile(PROFILE))  # a twin's scenes are made from its base's


# A run with another seed is <run>~s<seed> (config `seeds`): its scene is the
# run's with that seed (rule seed_scene), and every stage runs on it as on the run.
SEED_MARK = "~s"


def extra_seeds(profile, run):
    s = config.get("seeds", {}).get(profile, [])
    return list(s.get(run, [])) if isinstance(s, dict) else list(s)


def seed_variants(profile, run):
    return [f"{run}{SEED_MARK}{k}" for k in extra_seeds(profile, run)]


def all_extra_seeds(profile):
    return sorted({k for run in RUNS for k in extra_seeds(profile, run)})


wildcard_constraints:
    profile="|".join(sorted(PROFILES)),
    run=f"({'|'.join(sorted(RUNS))})({SEED_MARK}[0-9]+)?",
    stage="init|run",


# shear, resumed from its checkpoint when one is there, a refused checkpoint
# kept as .refused and the run started again (scripts/shear_resume.py). Shared by every shear rule.
def shear_shell(scene, out):
    return (f"{PY} {SCRIPTS}/shear_resume.py --shear {{params.prog}} --config {scene} --in {{input.init}} "
            f"--out {out} --log {{log}}")


SHEAR_SHELL = shear_shell("{input.scene}", "{output}")

# initialise, with the packings shared between scenes whose packing keys agree
# (/seed, /geometry, /grains/count, /grains/solid_fraction, /initialise: runs
# B, C, D; a run and its calibration point) in one folder of the results
# (engine/run/include/granular/packing_store.hpp). The tradeoff sweep makes its
# own: it measures what each packing costs.
PACKINGS = f"{RES}/packings"
INITIALISE_SHELL = f"{{params.prog}} --config {{input.scene}} --out {{output}} --packings {PACKINGS} > {{log}} 2>&1"


def prog(name):
    return f"{BIN}/{name}"


def run_path(profile, run, name):
    return f"{RES}/{profile}/{run}/{name}"


def has(run, stage):
    return run in RUNS and stage in RUNS[run]


# Figures: name -> the files it reads (figure_list.py); a figure is built
# by default only when every run it needs is configured with that measurement.
from scripts.granular_workflow.figure_list import FIGURES, GAP_FIGURES  # noqa: E402


def _available(run, fname):
    stage = fname.split(".")[0]
    return run in RUNS and (stage == "run" or stage in RUNS[run])


def figure_enabled(fig):
    return all(_available(r, f) for r, f in FIGURES[fig])


def figure_inputs(fig):
    def inputs(wildcards):
        return [run_path(wildcards.profile, r, f) for r, f in FIGURES[fig]]

    return inputs


def all_figures(profile):
    out = []
    for fig in FIGURES:
        if figure_enabled(fig):
            out += [f"{RES}/{profile}/figures/{fig}.png", f"{RES}/{profile}/figures/{fig}.pdf"]
    return out


def xdmf_targets(profile):
    if not config.get("xdmf", True):
        return []
    return [run_path(profile, run, "run.xdmf") for run in RUNS]


def report_html(profile):
    return f"{RES}/{profile}/report.html"


def analysis_outputs(profile):
    out = []
    for run, stages in RUNS.items():
        for variant in [run] + seed_variants(profile, run):
            out.append(run_path(profile, variant, "run.h5"))
            out += [run_path(profile, variant, f"{s}.h5") for s in stages]
    return out


def benchmark_files(profile):
    out = []
    for run, stages in RUNS.items():
        out += [run_path(profile, run, f"benchmarks/{s}.tsv") for s in ["initialise", "shear"] + list(stages)]
    return out


# Cheap jobs never go to a cluster queue.
localrules:
    all,
    figure,
    report,
    xdmf,
    export_gsd,
    movie,


# ---- simulation: the functions of rules/simulate.smk


def _scene(wildcards):
    if SEED_MARK in wildcards.run:
        return f"{RES}/{wildcards.profile}/seeds/{wildcards.run}.json"
    return scene_file(wildcards.profile, wildcards.run)


def _paper(wildcards):
    return wildcards.profile == "paper"


# ---- figures: the functions of rules/figures.smk


def _figure_rule_inputs(wildcards):
    return figure_inputs(wildcards.fig)(wildcards)


# ---- the studies' points: the functions of rules/study.smk


def study_point(wc):
    return STUDIES[wc.study][wc.profile][wc.point]


def _study_base_scene(wildcards):
    """The profile's scene a point derives from (theory points derive from none)."""
    if wildcards.study.startswith("studies/"):
        study = STUDY_FILES[wildcards.study.split("/", 1)[1]]
        run = study.runs[wildcards.point]
        return [scene_file(wildcards.profile, run) if run else os.path.join(ROOT, study.base)]
    family, rest = wildcards.point.split("-", 1)
    run = rest.split("-", 1)[0]
    return [scene_file(wildcards.profile, run)] if family != "theory" else []


def _summary_inputs(wc):
    """run.h5, and order.h5 for a point between walls (the crystalline fraction), unless its study says not."""
    d = f"{RES}/{wc.profile}/{wc.study}/{wc.point}"
    couette = study_point(wc)["geometry"]["kind"] == "couette"
    wants = STUDY_NEEDS_ORDER.get(wc.study, {}).get((wc.profile, wc.point), True)
    return [point_run(wc)] + ([f"{d}/order.h5"] if couette and wants else [])


# ---- a study in one file: the functions of rules/studies.smk
def profile_bases(profile):
    """{run: scene} of a profile's scenes at hand."""
    if profile not in PROFILES:
        return None
    bases = {}
    for run in RUNS:
        if os.path.exists(scene_file(profile, run)):
            with open(scene_file(profile, run)) as f:
                bases[run] = json.load(f)
    return bases


def share_runs():
    """One run for the points of every study that are the same run (study_file.scene_key: the scene
    but for its name and analysis settings): the first point, in the order calibration, fidelity,
    the study files, runs it; the others read its run.h5 and keep their own scene and measurements
    (RUN_OF_POINT). Returns {(study, profile, point): the <study>/<point> whose run it is}."""
    owners, shared = {}, {}
    order = ["calibration", "fidelity"] + [s for s in STUDIES if s not in ("calibration", "fidelity")]
    for study in order:
        for profile, points in STUDIES.get(study, {}).items():
            for point, scene in points.items():
                key = (profile, study_file.scene_key(scene))
                if key in owners:
                    o_study, o_point = owners[key]
                    RUN_OF_POINT[(study, profile, point)] = f"{RES}/{profile}/{o_study}/{o_point}/run.h5"
                    shared[(study, profile, point)] = f"{o_study}/{o_point}"
                else:
                    owners[key] = (study, point)
    return shared


def load_study_file(study):
    """config/studies/<study>.yaml (or the study file at the path `study`) as a Study in STUDY_FILES,
    its points registered in STUDIES, each point's folder its own or that of the fidelity or
    calibration point that is the same run (study_dirs, once share_runs ran)."""
    path = study if study.endswith((".yaml", ".yml")) else os.path.join(ROOT, "config", "studies", f"{study}.yaml")
    study = study_file.load(os.path.abspath(path), ROOT, profile_bases)
    name = study.name
    study.file = os.path.abspath(path)
    STUDIES[f"studies/{name}"] = {study.profile: study.points}
    STUDY_FILES[name] = study
    return study


def study_dirs(name):
    """point -> (its folder, the <study>/<point> whose run it is, or None), once share_runs ran."""
    study = STUDY_FILES[name]
    return {p: (f"{RES}/{study.profile}/studies/{name}/{p}", SHARED_RUNS.get((f"studies/{name}", study.profile, p)))
            for p in study.points}


STUDY_FILES = {}  # name -> Study: the study of --config study=NAME and the profile's scan
RUN_OF_POINT = {}  # (study, profile, point) -> the run.h5 of an earlier point that is the same run
SHARED_RUNS = {}  # (study, profile, point) -> the <study>/<point> whose run it is (share_runs)


def point_run(wc):
    """A study point's run.h5: its own, or that of the point whose run it is."""
    return RUN_OF_POINT.get((wc.study, wc.profile, wc.point), f"{RES}/{wc.profile}/{wc.study}/{wc.point}/run.h5")


def study_dir(name):
    return f"{RES}/{STUDY_FILES[name].profile}/studies/{name}"


def study_point_files(name):
    """Every file the study's table reads: each point's run.h5 and the stages its group measures."""
    study = STUDY_FILES[name]
    return [f for p, (d, _) in study_dirs(name).items()
            for f in [_run_h5(name, p)] + [f"{d}/{stage}.h5" for stage in study_file.stages(study, p)]]


def _run_h5(name, point):
    study = STUDY_FILES[name]
    return RUN_OF_POINT.get((f"studies/{name}", study.profile, point), f"{study_dirs(name)[point][0]}/run.h5")


def study_manifest(name):
    """Each point's folder, run, values, seed and the run it reuses, for study_table.py and scan.py."""
    study = STUDY_FILES[name]
    return {p: {"dir": d, "run_h5": _run_h5(name, p), "run": study.runs[p], "values": study.values[p],
                "seed": study.points[p]["seed"], "reuses": r} for p, (d, r) in study_dirs(name).items()}


def study_targets(name):
    d = study_dir(name)
    return [f"{d}/summary.csv", f"{d}/study.html"] + [f"{d}/figures/{m}.png" for m in STUDY_FILES[name].plot]


def scan_name(profile):
    """The scan of a profile (issue 35): config/studies/scan-<profile>.yaml, where there is one."""
    return f"scan-{profile}" if os.path.exists(os.path.join(ROOT, "config", "studies", f"scan-{profile}.yaml")) else None


def scan_targets(profile):
    name = scan_name(profile)
    if not name or name not in STUDY_FILES:
        return []
    return [f"{RES}/{profile}/scan.csv", f"{RES}/{profile}/windows.json", f"{RES}/{profile}/scan.json",
            f"{RES}/{profile}/figures/scan_map.png", f"{RES}/{profile}/figures/states.png"]

# ---- the fidelity study: the functions of rules/fidelity.smk


def _fdir(profile):
    return f"{RES}/{profile}/fidelity"


def fidelity_targets(profile):
    if profile not in FIDELITY:
        return []
    figs = [f"{RES}/{profile}/figures/{n}.{x}" for n in FIDELITY_FIGURES for x in ("png", "pdf")]
    return [f"{_fdir(profile)}/fidelity.json", f"{_fdir(profile)}/fidelity.md"] + figs


# ---- the calibration: the functions of rules/calibration.smk


def calibration_json(profile):
    return f"{RES}/{profile}/calibration.json"


# ---- inside the gap and the rheology: the functions of rules/gap.smk


def _variants(profile, run):
    return [run] + seed_variants(profile, run)


def _profiles_inputs(wc):
    runs = [run_path(wc.profile, v, "run.h5") for v in _variants(wc.profile, wc.run)]
    orders = [run_path(wc.profile, v, "order.h5") for v in _variants(wc.profile, wc.run)] if has(wc.run, "order") else []
    return {"runs": runs, "orders": orders}


def _study_summaries(profile):
    """Every point's summary.json of the studies that have this profile (calibration, fidelity)."""
    out = []
    for study in ("calibration", "fidelity"):
        out += [f"{RES}/{profile}/{study}/{p}/summary.json" for p in STUDIES.get(study, {}).get(profile, {})]
    return out


def _rheology_inputs(wc):
    twin = twin_profile(wc.profile)
    return {
        "runs": [run_path(wc.profile, v, "run.h5") for r in RUNS for v in _variants(wc.profile, r)],
        "calibrated": [run_path(twin, v, "run.h5") for r in RUNS for v in _variants(twin, r)] if twin else [],
        "summaries": _study_summaries(wc.profile),
    }


def gap_targets(profile):
    figs = [f"{RES}/{profile}/figures/{n}.{x}" for n in GAP_FIGURES for x in ("png", "pdf")]
    return [run_path(profile, r, "profiles.h5") for r in RUNS] + [f"{RES}/{profile}/rheology.csv"] + figs


# ---- the movie: the functions of rules/movie.smk


def movie_files(profile, run):
    return [run_path(profile, run, "movie.mp4"), run_path(profile, run, "movie-poster.png")]


def report_movies(profile):
    """Run E's movie for the profile's report; the calibrated twin's once it has been made (on request:
    snakemake results/<profile>-calibrated/E/movie.mp4), which then reruns the report."""
    if REPORT_MOVIE_RUN not in RUNS:
        return []
    twin = twin_profile(profile)
    made = twin and all(os.path.exists(p) for p in movie_files(twin, REPORT_MOVIE_RUN))
    return movie_files(profile, REPORT_MOVIE_RUN) + (movie_files(twin, REPORT_MOVIE_RUN) if made else [])


# ---- the report: the functions of rules/report.smk


def twin_inputs(profile):
    """A profile with a calibrated twin: the twin's figures and data, and the calibration."""
    t = twin_profile(profile)
    if t is None:
        return []
    return all_figures(t) + gap_targets(t) + analysis_outputs(t) + benchmark_files(t) + [calibration_json(profile)]


def twin_flags(profile):
    t = twin_profile(profile)
    if t is None:
        return ""
    seeds = all_extra_seeds(t)
    return (f"--twin {RES}/{t} --calibration {calibration_json(profile)}"
            + (f" --twin-seeds {' '.join(map(str, seeds))}" if seeds else ""))


# ---- speed against accuracy: the functions of rules/tradeoff.smk


def _load_scene(path):
    with open(path) as f:
        return json.load(f)


def _sims(profile, run):
    return {s.sim_id: s for p in SWEEPS[profile][run] for s in p.sims()}


def _tdir(profile, run):
    return f"{RES}/{profile}/tradeoff/{run}"


def _win(x):
    return tp._num(x)  # the transient, spelled as in the window folder's name


def tradeoff_point_files(profile, run, p):
    """The files one point reads, per seed."""
    out = []
    for s in p.sims():
        d = f"{_tdir(profile, run)}/sim/{s.sim_id}"
        files = {
            "seed": s.seed,
            "run": f"{d}/run.h5",
            "shear_benchmark": f"{d}/benchmarks/shear.tsv",
            "init_benchmark": f"{_tdir(profile, run)}/init/{s.init_id}/benchmarks/initialise.tsv",
            "init_cpu": f"{_tdir(profile, run)}/init/{s.init_id}/cpu_seconds.txt",
            "spectra": f"{d}/w{_win(p.transient)}/spectra.h5",
        }
        if _wants_order(profile, run, p):
            files["order"] = f"{d}/order.h5"
        out.append(files)
    return out


def _wants_order(profile, run, p):
    # The crystal fraction, for the finite-size finding: every size at the reference's length.
    ref = SWEEPS[profile][run][0]
    return p.axis in ("grid", "reference") and p.t_star == ref.t_star


def tradeoff_inputs(profile):
    out = []
    for run, pts in SWEEPS.get(profile, {}).items():
        for p in pts:
            for files in tradeoff_point_files(profile, run, p):
                out += [v for k, v in files.items() if k != "seed"]
    return sorted(set(out))


def tradeoff_figures(profile):
    return [f"{RES}/{profile}/figures/tradeoff_{run}.{ext}" for run in SWEEPS.get(profile, {}) for ext in ("png", "pdf")]


def tradeoff_targets(profile):
    if profile not in SWEEPS:
        return []
    return [f"{RES}/{profile}/tradeoff.h5", f"{RES}/{profile}/tradeoff.html"] + tradeoff_figures(profile)


def tradeoff_in_report(profile):
    """The report's tradeoff section (and what it needs), when the profile asks for it."""
    if profile not in SWEEPS or not TRADEOFF[profile].get("report", True):
        return []
    return [f"{RES}/{profile}/tradeoff.h5"] + tradeoff_figures(profile)


def _sim(wc):
    s = _sims(wc.profile, wc.trun).get(wc.sim_id)
    if s is None:
        raise ConfigError(f"{wc.profile}/tradeoff/{wc.trun}/sim/{wc.sim_id}: not a point of the sweep in config.yaml")
    return s


def _tradeoff_base_scene(wc):
    return scene_file(wc.profile, wc.trun)


def _run_transient(wc):
    """The transient of a run's own scene (snapshots, order window): its first point's."""
    for p in SWEEPS[wc.profile][wc.trun]:
        if any(s.sim_id == wc.sim_id for s in p.sims()):
            return p.transient
    raise ConfigError(f"{wc.profile}/tradeoff/{wc.trun}/sim/{wc.sim_id}: not a point of the sweep in config.yaml")


def _init_of(wc):
    return f"{_tdir(wc.profile, wc.trun)}/init/{_sim(wc).init_id}/init.h5"


def _packing_id(wc):
    for s in _sims(wc.profile, wc.trun).values():
        if s.init_id == wc.init_id:
            return s.sim_id
    raise ConfigError(f"{wc.profile}/tradeoff/{wc.trun}/init/{wc.init_id}: no point of the sweep has this size and seed")


def _manifest(profile):
    return {run: [tp.manifest_entry(p, tradeoff_point_files(profile, run, p)) for p in pts]
            for run, pts in SWEEPS.get(profile, {}).items()}
