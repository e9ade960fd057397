"""Our files in the field's own tools (issue 17), on the ci run E's outputs:
MDAnalysis's H5MD reader opens init.h5 and run.h5 (positions, velocities,
box and times equal ours); ParaView (pvpython on an Xvfb display: its offscreen
mode still wants one) reads the XDMF sidecar with each of its two
readers (XDMF Reader, Xdmf3 Reader) and renders the last snapshot to a PNG.
The GSD export is opened with gsd in test_workflow.py.
"""

import os
import re
import select
import shutil
import subprocess
import warnings

import h5py
import numpy as np
import pytest

HERE = os.path.dirname(__file__)


def _ok(ci_run):
    assert ci_run.proc.returncode == 0, ci_run.proc.stderr[-3000:]


def test_mdanalysis_reads_init_and_run(ci_run):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)  # MDAnalysis 2.4 imports xdrlib
        import MDAnalysis as mda

    _ok(ci_run)
    for name in ("init.h5", "run.h5"):
        path = ci_run.profile_dir / "E" / name
        with h5py.File(path) as f:
            pos = f["/particles/grains/position/value"][()]
            vel = f["/particles/grains/velocity/value"][()]
            time = f["/particles/grains/position/time"][()]
            box = f["/particles/grains/box/edges/value"][()]
        u = mda.Universe.empty(pos.shape[1], trajectory=False)
        u.load_new(str(path), format="H5MD", convert_units=False)
        assert u.trajectory.n_frames == pos.shape[0] >= 1, name
        for i, ts in enumerate(u.trajectory):
            np.testing.assert_array_equal(ts.positions, pos[i].astype(np.float32), err_msg=f"{name} frame {i}")
            np.testing.assert_array_equal(ts.velocities, vel[i].astype(np.float32), err_msg=f"{name} frame {i}")
            assert ts.time == pytest.approx(time[i], rel=1e-6), (name, i)
            np.testing.assert_allclose(ts.dimensions, list(np.diagonal(box[i])) + [90, 90, 90], rtol=1e-6)


@pytest.fixture(scope="module")
def x_display(tmp_path_factory):
    """A private Xvfb for the module. -noreset: by default the server resets when its last client
    leaves, and a client that connects during the reset is refused: beside ctest -j2 that was
    14 pvpython runs in 61. -displayfd: the server takes the first display it can bind, where
    xvfb-run -a guesses one from /tmp's lock files."""
    xvfb = shutil.which("Xvfb")
    assert xvfb, "Xvfb missing: bash .ci/deps installs xvfb"
    r, w = os.pipe()
    cmd = [xvfb, "-displayfd", str(w), "-screen", "0", "1024x768x24", "-nolisten", "tcp", "-noreset"]
    log = tmp_path_factory.mktemp("xvfb") / "xvfb.log"  # a file, not a pipe nobody reads: it could fill
    with open(log, "w") as err:
        server = subprocess.Popen(cmd, pass_fds=(w,), stdout=subprocess.DEVNULL, stderr=err)
    os.close(w)
    number = b""
    while not number.endswith(b"\n") and select.select([r], [], [], 60)[0]:
        chunk = os.read(r, 16)
        if not chunk:
            break
        number += chunk
    os.close(r)
    if not number.strip():
        server.kill()
        server.wait(timeout=30)
        pytest.fail(f"Xvfb gave no display ({log}): " + log.read_text(errors="replace")[-2000:])
    yield ":" + number.decode().strip()
    server.terminate()
    server.wait(timeout=30)


@pytest.mark.parametrize("reader", ["XDMFReader", "Xdmf3ReaderS"])
def test_paraview_renders_a_snapshot(ci_run, tmp_path, reader, x_display):
    """Both readers ParaView's open dialog offers for run.xdmf: the legacy one and Xdmf3."""
    pvpython = shutil.which("pvpython")
    assert pvpython, "pvpython missing: bash .ci/deps installs python3-paraview"
    _ok(ci_run)
    xdmf = ci_run.profile_dir / "E" / "run.xdmf"
    png = tmp_path / f"E-last-snapshot-{reader}.png"
    script = os.path.join(HERE, "pv_render.py")
    cmd = [pvpython, script, str(xdmf), str(png), reader]
    env = dict(os.environ, DISPLAY=x_display)
    env.pop("XAUTHORITY", None)
    # Twice at most: a render that fails once under load is not ours to test.
    errors = []
    for _ in range(2):
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=600, env=env)
        if p.returncode == 0:
            break
        errors.append("\n".join(line for line in p.stderr.splitlines() if not re.match(r"\s+\d+\s+0x", line))[:3000])
    assert p.returncode == 0, "\n---\n".join(errors)
    if errors:
        print("\npvpython failed once, then rendered:\n" + errors[0])
    last = [line for line in p.stdout.splitlines() if line.startswith("points")][-1].split()
    with h5py.File(ci_run.profile_dir / "E" / "run.h5") as f:
        grains = f["/particles/grains/position/value"]
        walls = f["/particles/walls/position/value"]
        frames, points = grains.shape[0], grains.shape[1] + walls.shape[1]
        shown = np.concatenate([grains[-1], walls[-1]])
    # Every grain and hemisphere, one vertex cell each (else nothing is drawn), at the last frame's places.
    assert int(last[1]) == points and int(last[3]) == points and int(last[5]) == frames, last
    bounds = np.array(last[7:13], dtype=float).reshape(3, 2)
    np.testing.assert_allclose(bounds, np.stack([shown.min(axis=0), shown.max(axis=0)], axis=1), rtol=1e-7, atol=1e-12)
    import matplotlib.image

    image = matplotlib.image.imread(str(png))
    assert image.shape[:2] == (600, 800)
    # Grains drawn: many colours, not a blank view.
    colours = np.unique((image[..., :3] * 255).astype(np.uint8).reshape(-1, 3), axis=0)
    background = (image[..., :3] == image[0, 0, :3]).all(axis=-1).mean()
    assert len(colours) > 100 and background < 0.97, (len(colours), background)
    # Coloured by velocity (red and blue), not left a solid grey: strongly saturated pixels.
    rgb = image[..., :3]
    saturated = (rgb.max(axis=-1) - rgb.min(axis=-1) > 0.3).mean()
    assert saturated > 0.01, saturated
    print(f"\nParaView ({reader}) rendered {png}")
