"""The report's verdicts (granular_workflow/claims.py): one claim's rule (verdict) and the agreement over
seeds (across_seeds)."""

import math

import pytest

from granular_workflow import claims

NAN = float("nan")


@pytest.mark.parametrize("claim, value, error, word", [
    ({"kind": "value", "paper": 10.0}, 10.5, 0.1, "agrees"),
    ({"kind": "value", "paper": 10.0}, 12.0, 0.1, "differs"),
    ({"kind": "value", "paper": 10.0}, 12.0, 1.5, "inconclusive"),
    ({"kind": "value", "paper": 10.0, "tol": 0.3}, 12.0, 0.1, "agrees"),
    ({"kind": "abs", "paper": 0.0, "tol": 0.3}, 0.2, 0.05, "agrees"),
    ({"kind": "abs", "paper": 0.0, "tol": 0.3}, -0.5, 0.05, "differs"),
    ({"kind": "factor", "paper": 0.015}, 0.02, NAN, "agrees"),
    ({"kind": "factor", "paper": 0.015}, 0.001, NAN, "differs"),
    ({"kind": "below", "paper": 0.1}, 0.05, NAN, "agrees"),
    ({"kind": "above", "paper": 0.1}, 0.05, NAN, "differs"),
    ({"kind": "qualitative", "paper": None}, 0.5, NAN, "qualitative"),
    ({"kind": "value", "paper": 10.0}, NAN, NAN, "n/a"),
])
def test_verdict(claim, value, error, word):
    assert claims.verdict(claim, value, error)[0] == word


def _row(value, word):
    return {"id": "x", "ours": value, "verdict": word, "how": "", "error": NAN}


@pytest.mark.parametrize("seeds, word, count", [
    ([("agrees", 1.0)], "agrees", 1),
    ([("agrees", 1.0), ("agrees", 1.1), ("agrees", 0.9)], "agrees", 3),
    ([("differs", 5.0), ("differs", 6.0)], "differs", 2),
    ([("agrees", 1.0), ("differs", 3.0), ("agrees", 1.1)], claims.SEED_DEPENDENT, 3),
    ([("agrees", 1.0), ("n/a", NAN), ("n/a", NAN)], "agrees", 1),  # a seed that was not run does not vote
    ([("agrees", 1.0), ("inconclusive", 1.4)], claims.SEED_DEPENDENT, 2),
])
def test_a_verdict_stands_only_where_every_seed_gives_it(seeds, word, count):
    per_seed = [[_row(v, w)] for w, v in seeds]
    row = claims.across_seeds(per_seed)[0]
    assert row["verdict"] == word
    assert row["seeds"] == count
    if count > 1:
        finite = [v for _, v in seeds if math.isfinite(v)]
        assert row["spread"] == (min(finite), max(finite))
    else:
        assert row["spread"] is None


def _claim(cid, word, seeds=1):
    return {"id": cid, "figure": "fig02", "run": "B", "claim": f"claim {cid}", "short": cid, "ours": 1.0,
            "verdict": word, "how": "", "note": "", "seeds": seeds, "spread": None}


def test_the_phenomena_sort_each_claim_by_where_it_agrees_and_leave_out_fitted_ones():
    stated = [_claim(c, w) for c, w in [("a", "agrees"), ("b", "differs"), ("c", "agrees"), ("d", "differs"),
                                        ("e", "qualitative"), ("f", "agrees")]]
    calibrated = [_claim(c, w) for c, w in [("a", "agrees"), ("b", "agrees"), ("c", "differs"),
                                            ("d", "inconclusive"), ("e", "n/a"), ("f", "agrees")]]
    cal = claims.Calibrated(calibrated, {}, ["f"])
    groups = claims.phenomena(stated, cal)
    assert list(groups) == list(claims.PHENOMENA)
    assert [len(v) for v in groups.values()] == [1, 1, 1, 1, 1]
    assert groups[claims.PHENOMENA[1]] == ["fig02: b"]
    assert cal.verdict(calibrated[-1]) == claims.FITTED and cal.verdict(calibrated[0]) == "agrees"
    assert len(cal.judged()) == 5 and cal.counts()["agrees"] == 2 and sum(cal.counts().values()) == 5


def test_calibrated_md_renders_from_the_data_and_a_missing_field_stops_it():
    jinja2 = pytest.importorskip("jinja2")
    from granular_workflow import templates

    stated = [_claim("a", "agrees", 2) | {"paper": 0.5, "spread": (0.9, 1.1)}, _claim("b|c", "n/a", 0)]
    cal = claims.Calibrated([_claim("a", "differs"), _claim("b|c", "agrees")], {}, ["b|c"])
    md = templates.render("calibrated.md", profile="ci", rows=stated, cal=cal, phenomena=claims.phenomena(stated, cal))
    assert md.startswith("### The ci profile's claims, as stated and calibrated\n\n") and md.endswith(" |\n")
    assert "fitted to b|c, which" in md and "1 (2 seeds: 0.9 to 1.1)" in md
    assert "| fig02 | B | b/c | - | not measured | n/a | 1 (one seed) | fitted |" in md
    with pytest.raises(jinja2.UndefinedError):
        templates.render("calibrated.md", profile="ci", rows=stated, cal=cal)
