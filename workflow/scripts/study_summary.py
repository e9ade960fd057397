"""One point of a study in numbers (granular_workflow/studies.py, `summary`), as JSON.

    study_summary.py RUN.h5 [ORDER.h5] OUT.json
"""

import json
import sys

from granular_workflow import studies

if __name__ == "__main__":
    args = sys.argv[1:]
    s = studies.summary(args[0], args[1] if len(args) == 3 else None)
    with open(args[-1], "w") as out:
        json.dump(studies.finite(s), out, indent=1)
