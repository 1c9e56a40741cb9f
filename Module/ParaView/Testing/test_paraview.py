"""The SLIM ParaView plugin's tests, run by ctest from the main build with /usr/bin/python3.

    test_paraview.py ranks --input TREE --ranks 1,2,3 --out DIR
        pvbatch on one rank and `mpiexec -n N pvbatch` on N: the images must match (at most
        0.1% of the pixels more than 2 apart, none more than 48), every rank must draw part of the tree and
        none the whole (the tree is distributed); writes the images and difference images.
    test_paraview.py pvserver --input TREE --ranks 2 --out DIR
        `mpiexec -n 2 pvserver` and a pvpython client that loads the plugin on both sides and
        renders on the server; the image must match pvbatch's on one rank.
    test_paraview.py fit --input POINTS --out DIR
        pvbatch fits the points through the plugin's proxies (slim_fit.py); the tree it writes
        must be a valid SLIM tree (read back with this build's vtkSLIMReader).

Every run fails when ParaView logs an element of the plugin's XML that it could not create.

Exit 0 pass, 1 fail (one line saying why), 77 skip (the ParaView environment cannot be made
here, or the input is absent): ctest's SKIP_RETURN_CODE.
"""
import argparse
import glob
import json
import os
import re
import signal
import socket
import subprocess
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter

SKIP = 77
HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(HERE)))
ENV = os.path.join(SOURCE, "Utilities", "ParaView", "pv-env.sh")
XVFB = [os.path.join(HERE, "with-xvfb.sh")]
MPI = ["mpiexec", "--allow-run-as-root", "--oversubscribe"]


class Failure(Exception):
    pass


def load_png(path):
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    image = r.GetOutput()
    w, h, _ = image.GetDimensions()
    if w * h <= 1:
        raise Failure("%s: not a readable PNG" % path)
    return vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, -1)[..., :3].astype(int)


def write_png(path, rgb):
    image = vtkImageData()
    image.SetDimensions(rgb.shape[1], rgb.shape[0], 1)
    image.GetPointData().SetScalars(numpy_to_vtk(rgb.reshape(-1, 3).astype(np.uint8)))
    w = vtkPNGWriter()
    w.SetFileName(path)
    w.SetInputData(image)
    w.Write()


# What vtkSMProxy logs for an element of the plugin's XML that names no known class.
PROXY_ERROR = "Could not create object of type"


def run(cmd, log, env=None, timeout=300):
    """Run cmd, its output in log; Failure (with the log's tail) when it fails."""
    with open(log, "w") as f:
        # A session of its own, so that a run past its time is stopped whole (mpiexec, the
        # ranks, Xvfb), not only the namespace's first process.
        p = subprocess.Popen(cmd, stdout=f, stderr=subprocess.STDOUT, env=env,
                             start_new_session=True)
        try:
            p.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait()
            raise Failure("%s ran past %d s (log: %s)" % (" ".join(cmd[:8]), timeout, log))
    if p.returncode == SKIP:
        with open(log) as f:
            print(f.read().strip().splitlines()[-1])
        sys.exit(SKIP)
    if p.returncode != 0:
        with open(log) as f:
            tail = f.read().strip().splitlines()[-15:]
        raise Failure("%s exited %d:\n%s" % (" ".join(cmd[:6]), p.returncode, "\n".join(tail)))
    # The plugin's XML must load whole: ParaView only logs a property or domain it cannot
    # make (the run goes on without it).
    with open(log) as f:
        broken = [re.sub(r"\x1b\[[0-9;]*m", "", line).strip() for line in f
                  if PROXY_ERROR in line]
    if broken:
        raise Failure("%s: the plugin did not load cleanly: %s (log: %s)"
                      % (" ".join(cmd[:6]), broken[0], log))


def render_args(a, output, hits_gate=None):
    gate = a.hits_gate if hits_gate is None else hits_gate
    return (["--plugin", a.plugin, "--input", a.input, "-o", output, "--size", a.size,
             "--azimuth", str(a.azimuth), "--elevation", str(a.elevation)]
            + ([] if gate is None else ["--hits-gate", str(gate)]))


def pvbatch(a, ranks, output, stats=None, hits_gate=None):
    env = dict(os.environ)
    if stats:
        for old in glob.glob(stats + ".*"):
            os.remove(old)
        env["SLIM_PARAVIEW_STATS"] = stats
    cmd = [ENV] + XVFB + MPI + ["-n", str(ranks), "pvbatch", os.path.join(HERE, "slim_render.py")]
    run(cmd + render_args(a, output, hits_gate), output + ".log", env)


def rank_stats(stats, ranks):
    rows = []
    for r in range(ranks):
        path = "%s.%d" % (stats, r)
        if not os.path.exists(path):
            raise Failure("rank %d wrote no statistics (%s): it drew nothing" % (r, path))
        with open(path) as f:
            rows.append(json.loads(f.read().strip().splitlines()[-1]))
    return rows


def compare(a, reference, other, name):
    ref = load_png(reference)
    img = load_png(other)
    if ref.shape != img.shape:
        raise Failure("%s: size %s, one rank's %s" % (other, img.shape, ref.shape))
    background = ref[0, 0]
    covered = (np.abs(ref - background).max(axis=2) > 8).mean()
    if covered < 0.05:
        raise Failure("%s: the surface covers %.1f%% of the image" % (reference, 100 * covered))
    diff = np.abs(ref - img).max(axis=2)
    write_png(os.path.join(a.out, name + "-diff.png"),
              np.repeat(np.minimum(diff * 16, 255)[..., None], 3, axis=2))
    off = int((diff > a.threshold).sum())
    print("%s: largest difference %d, pixels > %d: %d of %d (surface %.0f%%)"
          % (name, diff.max(), a.threshold, off, diff.size, 100 * covered))
    # Equal within rounding, but for a few isolated pixels where two nodes' pass-1 hits tie
    # within float precision and the ranks' different summation orders pick differently. A
    # seam (pieces not clipped to their regions) is hundreds of pixels: 0.6% of the image
    # for the moai on 3 ranks.
    if off > a.max_pixels * diff.size or diff.max() > a.max_difference:
        raise Failure("%s differs from one rank's image: %d pixels by more than %d (at most "
                      "%.2f%% allowed), largest %d (at most %d) (%s)"
                      % (other, off, a.threshold, 100 * a.max_pixels, diff.max(),
                         a.max_difference, name + "-diff.png"))


def test_ranks(a):
    base = os.path.splitext(os.path.basename(a.input))[0]
    reference = os.path.join(a.out, "%s-1.png" % base)
    stats = os.path.join(a.out, "%s-stats" % base)
    pvbatch(a, 1, reference, stats + "-1")
    total = rank_stats(stats + "-1", 1)[0]["drawn_nodes"]
    if a.hits_gate:
        # The representation's SLIMHitsBlendGate must reach the mappers: one rank without it
        # draws the tree's fringe pixels that the gate drops.
        ungated = os.path.join(a.out, "%s-1-ungated.png" % base)
        pvbatch(a, 1, ungated, hits_gate=0.0)
        changed = int((np.abs(load_png(reference) - load_png(ungated)).max(axis=2) > 0).sum())
        print("hits gate %g: %d pixels differ from the ungated image" % (a.hits_gate, changed))
        if changed < 50:
            raise Failure("SLIMHitsBlendGate %g changed %d pixels (at least 50 expected on %s)"
                          % (a.hits_gate, changed, a.input))
    for n in (int(r) for r in a.ranks.split(",") if int(r) > 1):
        image = os.path.join(a.out, "%s-%d.png" % (base, n))
        pvbatch(a, n, image, "%s-%d" % (stats, n))
        rows = rank_stats("%s-%d" % (stats, n), n)
        drawn = [row["drawn_nodes"] for row in rows]
        print("%d ranks: nodes drawn per rank %s (one rank: %d)" % (n, drawn, total))
        if min(drawn) <= 0 or max(drawn) >= total:
            raise Failure("%d ranks: nodes drawn per rank %s, one rank %d: not distributed"
                          % (n, drawn, total))
        compare(a, reference, image, "%s-%d" % (base, n))


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def test_pvserver(a):
    base = os.path.splitext(os.path.basename(a.input))[0]
    reference = os.path.join(a.out, "%s-pvbatch-1.png" % base)
    pvbatch(a, 1, reference)
    image = os.path.join(a.out, "%s-pvserver-%s.png" % (base, a.ranks))
    stats = os.path.join(a.out, "%s-pvserver-stats" % base)
    env = dict(os.environ, SLIM_PARAVIEW_STATS=stats)
    for old in glob.glob(stats + ".*"):
        os.remove(old)
    server_log = os.path.join(a.out, "pvserver.log")
    cmd = [ENV] + XVFB + [os.path.join(HERE, "run_pvserver.sh"), a.ranks, str(free_port()),
                          server_log]
    run(cmd + render_args(a, image), image + ".log", env)
    rows = rank_stats(stats, int(a.ranks))
    print("pvserver on %s ranks: nodes drawn per rank %s"
          % (a.ranks, [row["drawn_nodes"] for row in rows]))
    compare(a, reference, image, "%s-pvserver-%s" % (base, a.ranks))


def test_fit(a):
    tree = os.path.join(a.out, "fitted.vtp")
    if os.path.exists(tree):
        os.remove(tree)
    cmd = [ENV] + XVFB + MPI + ["-n", "1", "pvbatch", os.path.join(HERE, "slim_fit.py"),
                                "--plugin", a.plugin, "--input", a.input, "-o", tree]
    run(cmd, tree + ".log")
    # This build's module (VTK 9.1; ctest sets PYTHONPATH).
    from vtkslim.vtkSLIMCore import vtkSLIMTree
    from vtkslim.vtkSLIMIO import vtkSLIMReader
    reader = vtkSLIMReader()
    reader.SetFileName(tree)
    reader.Update()
    problem = vtkSLIMTree.Check(reader.GetOutput())
    if problem:
        raise Failure("the tree written through ParaView is not valid: %s" % problem)
    print("fit through ParaView: %d nodes, %d leaves"
          % (vtkSLIMTree.GetNumberOfNodes(reader.GetOutput()),
             vtkSLIMTree.GetNumberOfLeaves(reader.GetOutput())))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("mode", choices=["ranks", "pvserver", "fit"])
    p.add_argument("--plugin", required=True)
    p.add_argument("--input", required=True)
    p.add_argument("--ranks", default="1,2,3")
    p.add_argument("--out", required=True)
    p.add_argument("--size", default="200x200")
    p.add_argument("--azimuth", type=float, default=30.0)
    p.add_argument("--elevation", type=float, default=10.0)
    p.add_argument("--hits-gate", type=float, help="the representation's SLIMHitsBlendGate")
    p.add_argument("--threshold", type=int, default=2, help="a pixel's allowed difference")
    p.add_argument("--max-pixels", type=float, default=0.001,
                   help="fraction of pixels allowed past --threshold")
    p.add_argument("--max-difference", type=int, default=48)
    a = p.parse_args()
    check = subprocess.run([ENV, "--check"], capture_output=True, text=True)
    if check.returncode != 0:
        print(check.stderr.strip() or "pv-env.sh --check failed")
        return SKIP
    if not os.path.exists(a.input):
        print("skipped: %s is absent (shared data)" % a.input)
        return SKIP
    if not os.path.exists(a.plugin):
        print("FAIL: the ParaView environment works here but %s is not built "
              "(Utilities/setup.sh builds it)" % a.plugin)
        return 1
    os.makedirs(a.out, exist_ok=True)
    try:
        {"ranks": test_ranks, "pvserver": test_pvserver, "fit": test_fit}[a.mode](a)
    except Failure as e:
        print("FAIL: %s" % e)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
