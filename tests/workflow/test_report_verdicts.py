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
