#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
# SPDX-License-Identifier: BSD-3-Clause
"""`slim render`'s inspection modes are readable (#16 item 6), on the project's torus.

    inspection_modes.py SLIM TREE.vtp OUTDIR

- `--color-by Error`: the range is the 1st to 99th percentile of the drawn nodes (the
  leaves), printed, not the root's error; the surface has many colours, not one;
- `--color-by Coefficients`: the output names the magnitude or the component used; a
  component out of range is refused in one line;
- a colour legend is drawn (the lookup table's hues in the right part of the image), and
  not with --no-legend;
- `--mode weights`: hardly any surface pixel is white (the sum of weights saturated);
- `--mode depth`: the surface's greys span most of 0 .. 255.
Prints what it measures; exit 1 on the first failure.
"""
import os
import re
import subprocess
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

SLIM, TREE, OUT = sys.argv[1:4]
os.makedirs(OUT, exist_ok=True)
ENV = dict(os.environ, SLIM_GL_BACKEND="egl", DISPLAY="")
COMMON = ["--size", "200x200", "--camera", "0,50,1"]
FAILED = []


def check(ok, what):
    print(("ok:   " if ok else "FAIL: ") + what)
    if not ok:
        FAILED.append(what)


def render(name, *args, status=0):
    path = os.path.join(OUT, name + ".png")
    run = subprocess.run([SLIM, "render", TREE, "-o", path] + COMMON + list(args),
                         capture_output=True, text=True, env=ENV, check=False)
    check(run.returncode == status, "slim render %s: exit %d (want %d)%s" % (
        " ".join(args), run.returncode, status, ("\n" + run.stderr) if run.stderr else ""))
    return path, run.stdout + run.stderr


def pixels(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    rgb = vtk_to_numpy(image.GetPointData().GetScalars())[:, :3].astype(float)
    return rgb.reshape(h, w, 3)


def surface(rgb, legend_free=True):
    """The surface's pixels (not the background of the corner pixel), left of the legend."""
    part = rgb[:, : int(0.7 * rgb.shape[1])] if legend_free else rgb
    flat = part.reshape(-1, 3)
    return flat[np.any(flat != rgb[0, 0], axis=1)]


def hue_bins(rgb):
    """Coarse hue (12 bins) of saturated pixels."""
    mx, mn = rgb.max(1), rgb.min(1)
    sat = (mx - mn) > 60
    r, g, b = rgb[sat].T
    d = np.maximum(mx[sat] - mn[sat], 1e-9)
    hue = np.where(mx[sat] == r, ((g - b) / d) % 6,
                   np.where(mx[sat] == g, (b - r) / d + 2, (r - g) / d + 4)) / 6
    return set(np.floor(hue * 12).astype(int) % 12)


# The torus's leaves: what the default cut draws.
reader = vtkXMLPolyDataReader()
reader.SetFileName(TREE)
reader.Update()
data = reader.GetOutput().GetPointData()
child_count = vtk_to_numpy(data.GetArray("ChildCount"))
error = vtk_to_numpy(data.GetArray("Error"))[child_count == 0]
want = np.sort(error)[[(len(error) - 1) // 100, len(error) - 1 - (len(error) - 1) // 100]]

path, out = render("error", "--color-by", "Error")
m = re.search(r"colour: Error over \[([-0-9.e+]+), ([-0-9.e+]+)\], 1st to 99th percentile "
              r"of the (\d+) drawn nodes, legend on the right", out)
check(m is not None, "--color-by Error says its range: %r" % out.splitlines()[:1])
if m:
    got = np.array([float(m.group(1)), float(m.group(2))])
    check(int(m.group(3)) == len(error) and np.allclose(got, want, rtol=1e-3),
          "range %s over %s nodes = the leaves' 1st..99th percentile %s over %d (root's error %g)"
          % (got, m.group(3), want, len(error), vtk_to_numpy(data.GetArray("Error")).max()))
rgb = pixels(path)
hues = hue_bins(surface(rgb))
check(len(hues) >= 5, "--color-by Error: the surface has %d of 12 hues (>= 5)" % len(hues))
legend = rgb[:, int(0.75 * rgb.shape[1]):]
legend_hues = hue_bins(legend.reshape(-1, 3))
check(len(legend_hues) >= 6, "the legend shows %d of 12 hues (>= 6)" % len(legend_hues))

path, out = render("error-no-legend", "--color-by", "Error", "--no-legend")
rgb = pixels(path)
right = rgb[:, int(0.85 * rgb.shape[1]):].reshape(-1, 3)
check(np.all(right == rgb[0, 0]) and "legend on the right" not in out,
      "--no-legend: the image's right part is background")

_, out = render("coefficients", "--color-by", "Coefficients")
check("colour: |Coefficients| over" in out, "--color-by Coefficients names the magnitude")
_, out = render("coefficients-2", "--color-by", "Coefficients", "--color-component", "2")
check("colour: Coefficients[2] over" in out, "--color-component 2 names the component")
_, out = render("never", "--color-by", "Coefficients", "--color-component", "99", status=1)
check(re.fullmatch(r"slim: --color-component: must be magnitude or an integer in \[0, \d+\] "
                   r"for 'Coefficients' \(\d+ component\(s\)\), got 99\n", out) is not None,
      "a component out of range is refused in one line: %r" % out)

path, _ = render("weights", "--mode", "weights")
grey = surface(pixels(path), legend_free=False)[:, 0]
white = float(np.mean(grey >= 255))
check(white < 0.01, "--mode weights: %.1f%% of %d surface pixels white (< 1%%)"
      % (100 * white, len(grey)))

path, _ = render("depth", "--mode", "depth")
grey = surface(pixels(path), legend_free=False)[:, 0]
lo, hi = np.percentile(grey, [2, 98])
check(hi - lo >= 150, "--mode depth: the surface's greys span %g .. %g (2nd-98th percentile, "
      "a span >= 150)" % (lo, hi))

sys.exit(1 if FAILED else 0)
