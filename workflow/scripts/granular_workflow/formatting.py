"""Numbers and text as the pages and file names spell them: one home for each spelling."""

import html
import math


def esc(x):
    """Text as HTML: &, <, >, and both quotes."""
    return html.escape(str(x))


def fmt(v, digits=3):
    """A number in `digits` significant digits: '-' where there is none (None), 'n/a' where it is not
    finite, exponent form below 1e-3 and from 1e4 on; text as it is."""
    if v is None:
        return "-"
    if isinstance(v, str):
        return v
    if not math.isfinite(v):
        return "n/a"
    if v != 0 and (abs(v) < 1e-3 or abs(v) >= 1e4):
        return f"{v:.{digits - 1}e}"
    return f"{v:.{digits}g}"


def short(x):
    """The shortest spelling of a number for a name: 0.48, 1e-05 (a point's or scene's name carries it)."""
    return f"{x:g}"
