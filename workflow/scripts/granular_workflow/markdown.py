"""Markdown tables as the generated docs spell them (fidelity.md, calibrated.md, docs/FIDELITY.md's
calibrations). Its own module, imported by no study's code: a change here reruns the report and
the fidelity figures, no simulation."""


def cell(x):
    """Text as a Markdown table's cell: a | spelled /."""
    return str(x).replace("|", "/")


def table(head, rows):
    """A Markdown table: a header row of `head`, a row per item of `rows`."""
    return "\n".join(["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
                     + ["| " + " | ".join(cell(c) for c in r) + " |" for r in rows])
