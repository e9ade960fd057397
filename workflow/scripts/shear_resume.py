#!/usr/bin/env python3
"""shear, resumed from its checkpoint when one is there: every shear rule runs this.

    shear_resume.py --shear BIN/shear --config SCENE --in INIT.h5 --out RUN.h5 --log LOG

A killed shear leaves RUN.h5.checkpoint. With one there, shear --resume goes on
from it. shear refuses a checkpoint of another scene (edited meanwhile) or a
damaged one with exit 2: the checkpoint is then moved aside to
RUN.h5.checkpoint.refused (kept for a look, never deleted) and the run starts
again. Any other failure of the resumed run is shear's exit status. The log is
emptied first; shear's output and a line per decision go into it.
"""

import argparse
import os
import signal
import subprocess
import sys

REFUSED = 2  # shear's exit status for a checkpoint it will not run on


def say(log, text):
    with open(log, "a") as f:
        f.write(f"workflow: {text}\n")


def run(cmd, log):
    """Run shear, its output into the log; SIGINT and SIGTERM go on to it (it checkpoints on them)."""
    with open(log, "a") as f:
        child = subprocess.Popen(cmd, stdout=f, stderr=subprocess.STDOUT)
        for sig in (signal.SIGINT, signal.SIGTERM):
            signal.signal(sig, lambda s, _: child.send_signal(s))
        rc = child.wait()
    return rc if rc >= 0 else 128 - rc  # killed by a signal: as a shell says it


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--shear", required=True, help="the shear program")
    ap.add_argument("--config", required=True)
    ap.add_argument("--in", dest="init", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--log", required=True)
    a = ap.parse_args(argv)
    cmd = [a.shear, "--config", a.config, "--in", a.init, "--out", a.out]
    ckpt = a.out + ".checkpoint"
    open(a.log, "w").close()
    if os.path.exists(ckpt):
        say(a.log, f"resuming from {ckpt}")
        rc = run(cmd + ["--resume"], a.log)
        if rc != REFUSED:
            return rc
        os.replace(ckpt, ckpt + ".refused")
        say(a.log, f"the checkpoint was refused (exit 2); kept as {ckpt}.refused; starting again")
    return run(cmd, a.log)


if __name__ == "__main__":
    sys.exit(main())
