# SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
# SPDX-License-Identifier: BSD-3-Clause
"""The SLIM mapper against marching-cubes meshes, from Python: ``slim compare``.

The comparison is the C++ one of the ``slim compare`` command (one implementation): this
module runs it and reads its results back::

    import vtkslim.compare
    result = vtkslim.compare.compare(["bunny.ply"], "out", resolutions=(64, 128, 256))
    for row in result.rows:
        print(row["model"], row["row"], row["bytes"], row["fps_median"])
    print(result.report)        # out/report.md

For each model (a SLIM tree file, or a mesh or point cloud that is fitted first and, for a
mesh, kept as the truth) and the same cameras, the SLIM mapper and marching-cubes meshes
(``vtkSLIMPolygonizer``) at each resolution drawn by ``vtkPolyDataMapper``, a mesh
decimated to the tree's bytes (OpenMesh) and the source mesh: time to the first image,
triangles, bytes, frames per second, depth and normal error per pixel against a
supersampled reference, distance to the source mesh. The folder gets ``comparison.csv``,
``report.md``, the plots and the side-by-side, difference and zoom pictures.
"""

import csv
import os
import shutil
import subprocess

__all__ = ["CompareError", "ComparisonResult", "compare", "slim_executable"]


class CompareError(RuntimeError):
    """``slim compare`` refused its input or failed: the message is its one line."""


class ComparisonResult:
    """What one comparison wrote: its folder, rows (dicts of the CSV, numbers as floats
    where the CSV has one, None where it has none), and the paths of its files."""

    def __init__(self, output_dir, rows, log):
        self.output_dir = output_dir
        self.rows = rows
        self.log = log
        self.csv = os.path.join(output_dir, "comparison.csv")
        self.report = os.path.join(output_dir, "report.md")

    def images(self):
        """The PNG files written, sorted."""
        return sorted(os.path.join(self.output_dir, f) for f in os.listdir(self.output_dir)
                      if f.endswith(".png"))

    def rows_of(self, model):
        return [r for r in self.rows if r["model"] == model]


def slim_executable():
    """The ``slim`` tool: $SLIM_EXECUTABLE, else ``slim`` on PATH (``build/slim-env.sh``
    puts the build tree's first), else None."""
    path = os.environ.get("SLIM_EXECUTABLE")
    if path:
        return path
    return shutil.which("slim")


_TEXT_COLUMNS = ("model", "row", "kind")


def _parse(row):
    out = {}
    for key, value in row.items():
        if key in _TEXT_COLUMNS:
            out[key] = value
        elif value == "":
            out[key] = None
        else:
            out[key] = float(value)
    return out


def compare(models, output_dir, resolutions=(64, 128, 256, 512), size=(512, 512), views=3,
            frames=10, warmup=2, zoom=8, decimate=True, tolerance=None, backend=None,
            data=None, progress=None):
    """Run the comparison of ``models`` (paths or ``slim bench`` model names) into
    ``output_dir`` and return a ComparisonResult. ``progress``, if given, is called with
    each progress line. Raises CompareError with the tool's one-line message on bad input.
    """
    exe = slim_executable()
    if not exe:
        raise CompareError("the slim tool was not found (set SLIM_EXECUTABLE or PATH)")
    if isinstance(models, (str, os.PathLike)):
        models = [models]
    cmd = [exe, "compare"] + [os.fspath(m) for m in models]
    cmd += ["-o", os.fspath(output_dir),
            "--resolutions", ",".join(str(int(r)) for r in resolutions),
            "--size", "%dx%d" % (int(size[0]), int(size[1])),
            "--views", str(int(views)), "--frames", str(int(frames)),
            "--warmup", str(int(warmup)), "--zoom", str(int(zoom))]
    if not decimate:
        cmd.append("--no-decimate")
    if tolerance is not None:
        cmd += ["--tolerance", repr(float(tolerance))]
    if backend:
        cmd += ["--backend", backend]
    if data:
        cmd += ["--data", os.fspath(data)]
    log = []
    with subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True) as run:
        for line in run.stdout:
            line = line.rstrip("\n")
            log.append(line)
            if progress:
                progress(line)
        status = run.wait()
    if status != 0:
        errors = [l for l in log if l.startswith("slim: ") and not l.startswith("slim: warning")]
        raise CompareError(errors[-1][len("slim: "):] if errors else "slim compare exited with %d" % status)
    with open(os.path.join(os.fspath(output_dir), "comparison.csv"), newline="") as f:
        rows = [_parse(r) for r in csv.DictReader(f)]
    return ComparisonResult(os.fspath(output_dir), rows, log)
