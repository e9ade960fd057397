"""The paper's numbers, read from their one home, workflow/claims.yaml:
paper.value("meanP_B") is 0.81. Figures draw them beside ours; no script
spells them again."""

import functools
import os

import yaml

CLAIMS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "claims.yaml")


@functools.lru_cache(maxsize=None)
def _claims():
    with open(CLAIMS) as f:
        return {c["id"]: c for c in yaml.safe_load(f)}


def claim(claim_id):
    """The claim `claim_id` as claims.yaml states it (KeyError naming it if there is none)."""
    return _claims()[claim_id]


def value(claim_id):
    """The paper's number of the claim `claim_id` (KeyError naming it if there is none)."""
    claim = _claims()[claim_id]
    if claim.get("paper") is None:
        raise KeyError(f"{CLAIMS}: claim {claim_id} states no number")
    return claim["paper"]
