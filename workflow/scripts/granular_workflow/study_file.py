"""A study in one file, config/studies/<name>.yaml (config/study.schema.json): a base scene, the keys
to vary (JSON pointers, crossed or zipped), the seeds and the length; read, checked and expanded
into its points.

    study = load("config/studies/example.yaml", root, bases)   # bases(profile): {run: scene}, None if no such profile
    study.points   # {point name: scene}; a point name spells its values and seed: friction0.1-s2

Every refusal is one line naming the file, the key and what was expected (StudyError).
"""

import copy
import itertools
import json
import os
import re
from dataclasses import dataclass, field

import yaml

from . import scene_schema
from .formatting import short
from .studies import couette_scene

DEFAULT_MEASURE = ["order"]
DEFAULT_PLOT = ["P_star", "skewness", "crystalline_fraction", "mu"]


class StudyError(ValueError):
    pass


@dataclass
class Study:
    name: str
    path: str
    question: str
    profile: str
    base: str  # the run it starts from, or the scene file
    keys: list  # the varied JSON pointers, in the file's order
    values: dict  # point name -> {pointer: value}
    seeds: list
    points: dict  # point name -> scene
    runs: dict = field(default_factory=dict)  # point name -> the paper run it starts from (None: a scene file)
    measure: list = field(default_factory=list)
    plot: list = field(default_factory=list)
    spec: dict = field(default_factory=dict)  # the file as read
    file: str = ""  # its absolute path (the rules set it)
    base_file: str = ""  # the scene file it starts from (the rules set it)


def key_name(pointer):
    """A pointer's last part, as columns and point names spell it: /collision/friction -> friction."""
    return pointer.rsplit("/", 1)[-1]


def _set(scene, pointer, value, where):
    parts = pointer.strip("/").split("/")
    node = scene
    for p in parts[:-1]:
        if not isinstance(node.get(p), dict):
            raise StudyError(f"{where}: the scene has no object at /{p} (expected a pointer into the scene)")
        node = node[p]
    node[parts[-1]] = value


def _combinations(spec, where):
    keys = list(spec["vary"])
    lists = [spec["vary"][k] for k in keys]
    if spec.get("combine", "cross") == "zip":
        if len({len(v) for v in lists}) != 1:
            lengths = ", ".join(f"{k} {len(v)}" for k, v in zip(keys, lists))
            raise StudyError(f"{where}/combine: zip needs lists of one length (here {lengths})")
        return keys, [dict(zip(keys, vs)) for vs in zip(*lists)]
    return keys, [dict(zip(keys, vs)) for vs in itertools.product(*lists)]


def _spell(v):
    return "none" if v is None else short(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else str(v)


def _point_names(keys, combos, zipped):
    """A name for each combination: the values of the keys that move (zipped: of the first that moves,
    if it alone tells the points apart; a single combination: of every key), p1, p2, ... where the
    values do not spell a name."""
    moving = [k for k in keys if len({json.dumps(c[k]) for c in combos}) > 1] if len(combos) > 1 else list(keys)
    if zipped and moving and len({json.dumps(c[moving[0]]) for c in combos}) == len(combos):
        moving = moving[:1]
    names = ["-".join(f"{key_name(k)}{_spell(c[k])}" for k in moving) for c in combos]
    if len(set(names)) != len(names) or not all(re.fullmatch(r"[A-Za-z0-9_.+-]+", n) for n in names):
        names = [f"p{i + 1}" for i in range(len(combos))]
    return names


def point_scene(base, values, spec, seed, name):
    """The base with the point's values, run over the study's length as every study's points are
    (studies.couette_scene), or over its own (length "own"): the same state, length and seed as a
    calibration point give the same scene but for its name, so one run stands for both."""
    edited = copy.deepcopy(base)
    for k, v in list(spec.get("set", {}).items()) + list(values.items()):
        _set(edited, k, v, k)
    measure = set(spec.get("measure", DEFAULT_MEASURE))
    if spec["length"] == "own":  # the run's own end and sampling, averaged from its start
        s = edited
        s["seed"] = seed
        s["run"].pop("free_times", None)
        s["run"].pop("trajectory", None)
        if not {"gr", "spectra"} & measure:
            s.pop("analysis", None)
        s["name"] = name
        return s
    s = couette_scene(edited, edited["grains"]["solid_fraction"], spec["length"], seed)
    if not {"gr", "spectra"} & measure:
        s.pop("analysis", None)  # the analysis settings only the gr and spectra stages read
    s["name"] = name
    return s


def _read(path, root, where):
    try:
        with open(path) as f:
            spec = yaml.safe_load(f)
    except OSError as e:
        raise StudyError(f"{where}: cannot read it ({e.strerror}); expected a study file (config/study.schema.json)")
    except yaml.YAMLError as e:
        raise StudyError(f"{where}: not valid YAML ({str(e).splitlines()[0]})")
    with open(os.path.join(root, "config", "study.schema.json")) as f:
        schema = json.load(f)
    if not isinstance(spec, dict):
        raise StudyError(f"{where}: expected a mapping of study keys (config/study.schema.json)")
    error = scene_schema.first_error(spec, schema)
    if error:
        raise StudyError(f"{where}: {error[0]}: {error[1]} (config/study.schema.json)")
    if sum(k in spec for k in ("base", "scene", "groups")) != 1:
        raise StudyError(f"{where}: expected exactly one of base (a run of the profile), scene (a scene file) "
                         f"and groups (runs, each group with its own vary)")
    if ("groups" in spec) == ("vary" in spec):
        raise StudyError(f"{where}: /vary: expected vary at the top with base or scene, or in each of groups")
    return spec


def _groups(spec, profile_bases, root, where):
    """[(run or None, base scene, vary, group spec, where)] of the study's bases."""
    if "groups" not in spec:
        if "base" in spec:
            if spec["base"] not in profile_bases:
                raise StudyError(f"{where}: /base: the profile '{spec['profile']}' has no scene of run {spec['base']}")
            return [(None, profile_bases[spec["base"]], spec["vary"], spec, f"{where}: /vary")]
        try:
            with open(os.path.join(root, spec["scene"])) as f:
                base = json.load(f)
        except (OSError, json.JSONDecodeError) as e:
            raise StudyError(f"{where}: /scene: cannot read '{spec['scene']}' as a scene ({e})")
        return [(None, base, spec["vary"], spec, f"{where}: /vary")]
    out = []
    for i, g in enumerate(spec["groups"]):
        group = {**spec, **{k: g[k] for k in ("vary", "length", "measure", "combine") if k in g}}
        for run in g["runs"]:
            if run not in profile_bases:
                raise StudyError(f"{where}: /groups/{i}/runs: the profile '{spec['profile']}' has no scene "
                                 f"of run {run}")
            out.append((run, profile_bases[run], g["vary"], group, f"{where}: /groups/{i}/vary"))
    return out


def load(path, root, bases, name=None):
    """The study of `path`; bases(profile): {run: scene} of a profile, None where there is no such profile."""
    inside = os.path.abspath(path).startswith(os.path.abspath(root) + os.sep)
    where = os.path.relpath(path, root) if inside else path
    name = name or os.path.splitext(os.path.basename(path))[0]
    if not re.fullmatch(r"[A-Za-z0-9_-]+", name):
        raise StudyError(f"{where}: the file's name '{name}' names the study: expected letters, digits, _ and -")
    spec = _read(path, root, where)
    profile_bases = bases(spec["profile"])
    if profile_bases is None:
        raise StudyError(f"{where}: /profile: '{spec['profile']}' is not a profile of config/config.yaml")
    with open(os.path.join(root, "config", "scene.schema.json")) as f:
        scene_schema_doc = json.load(f)
    points, values, runs, keys = {}, {}, {}, []
    for run, base, vary, group, at in _groups(spec, profile_bases, root, where):
        group_keys, combos = _combinations({**group, "vary": vary}, at)
        keys += [k for k in group_keys if k not in keys]
        for combo, combo_name in zip(combos, _point_names(group_keys, combos, group.get("combine") == "zip")):
            for seed in spec["seeds"]:
                point = "-".join(p for p in (run, combo_name, f"s{seed}") if p)
                try:
                    scene = point_scene(base, combo, group, seed, f"{name}-{point}")
                except StudyError as e:
                    raise StudyError(f"{at}{e}")
                if isinstance(group["length"], dict) and "collisions" in group["length"] and "spectra" in scene.get(
                        "analysis", {}):
                    # A budget may end the run before its transient does, its length unknown until it
                    # ran: its spectra over the whole run, in segments that fit a short one.
                    scene["analysis"]["spectra"].update(window=None, welch_segments=2,
                                                        stft_segment=10 * scene["run"]["sample"]["t_star"])
                error = scene_schema.first_error(scene, scene_schema_doc)
                if error:
                    raise StudyError(f"{at}: point {point} makes a scene that breaks config/scene.schema.json "
                                     f"at {error[0]}: {error[1]}")
                if point in points:
                    raise StudyError(f"{at}: two points named {point}")
                points[point], values[point], runs[point] = scene, combo, run or spec.get("base")
    return Study(name=name, path=where, question=spec["question"], profile=spec["profile"],
                 base=spec.get("base", spec.get("scene", "")), keys=keys, values=values, seeds=spec["seeds"],
                 points=points, runs=runs, measure=spec.get("measure", DEFAULT_MEASURE),
                 plot=spec.get("plot", DEFAULT_PLOT), spec=spec)


def number(cell):
    """A summary.csv cell as a number: NaN where it holds none."""
    try:
        return float(cell)
    except (TypeError, ValueError):
        return float("nan")


def all_vary(spec):
    """Every varied pointer and its values, of the study or of all its groups (a group's last)."""
    out = dict(spec.get("vary", {}))
    for g in spec.get("groups", []):
        out.update(g["vary"])
    return out


def stages(study, point):
    """The measure stages a point runs beyond shear (its group's `measure`, else the study's)."""
    for g in study.spec.get("groups", []):
        if study.runs[point] in g["runs"] and "measure" in g:
            return g["measure"]
    return study.measure


def _without_nulls(x):
    if isinstance(x, dict):
        return {k: _without_nulls(v) for k, v in x.items() if v is not None}
    return x


def scene_key(scene):
    """What makes two runs the same run: the scene but for its name and its analysis settings (which
    only the measure stages read), a null key the same as an absent one (null is the default of every
    key of config/scene.schema.json that allows it)."""
    return json.dumps(_without_nulls({k: v for k, v in scene.items() if k not in ("name", "analysis")}),
                      sort_keys=True)
