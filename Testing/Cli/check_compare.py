#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
# SPDX-License-Identifier: BSD-3-Clause
"""`slim compare` end to end at small sizes, and the sanity of what it writes.

    check_compare.py run SLIM OUTDIR TREE     run slim compare on TREE (a SLIM tree) and on a
                                              torus mesh made here (fitted smooth, the truth),
                                              then check the CSV, report.md, PNGs and progress
                                              lines; then the mesh fitted by default (sharp
                                              nodes), kept as .vtp when it has any
    check_compare.py decimated OUTDIR         the decimated rows of OUTDIR/comparison.csv:
                                              bytes within 10% of the tree's

Prints "ok: ..." per check and exits 1 at the first failure.
"""
import csv
import os
import subprocess
import sys

RESOLUTIONS = (32, 64)


def fail(message):
    print("FAILED: " + message)
    sys.exit(1)


def ok(message):
    print("ok: " + message)


def read_rows(outdir):
    path = os.path.join(outdir, "comparison.csv")
    if not os.path.isfile(path):
        fail(path + " is missing")
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(row, key):
    value = row[key]
    if value == "":
        fail("%s/%s: %s is empty" % (row["model"], row["row"], key))
    return float(value)


def make_torus_mesh(path):
    """A torus mesh (R 1, r 0.4; 96 x 48 quads as triangles) as PLY: a mesh model whose fit
    takes many nodes (no single quadric holds a torus)."""
    from vtkmodules.vtkCommonComputationalGeometry import vtkParametricTorus
    from vtkmodules.vtkFiltersCore import vtkCleanPolyData
    from vtkmodules.vtkFiltersSources import vtkParametricFunctionSource
    from vtkmodules.vtkIOPLY import vtkPLYWriter
    torus = vtkParametricTorus()
    torus.SetRingRadius(1.0)
    torus.SetCrossSectionRadius(0.4)
    source = vtkParametricFunctionSource()
    source.SetParametricFunction(torus)
    source.SetUResolution(96)
    source.SetVResolution(48)
    source.GenerateTextureCoordinatesOff()
    source.GenerateNormalsOff()
    clean = vtkCleanPolyData()  # one point where the parametric seams meet (to rounding)
    clean.SetTolerance(1e-6)
    clean.SetInputConnection(source.GetOutputPort())
    writer = vtkPLYWriter()
    writer.SetInputConnection(clean.GetOutputPort())
    writer.SetFileName(path)
    writer.Write()


def png_stats(path):
    import numpy
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars())
    return image.GetDimensions(), float(numpy.std(pixels)), len(numpy.unique(pixels, axis=0))


def check_model(outdir, rows, model, has_mesh):
    mine = [r for r in rows if r["model"] == model]
    names = [r["row"] for r in mine]
    want = ["slim"] + ["mc %d" % c for c in RESOLUTIONS] + ["decimated"]
    want += ["source mesh"] if has_mesh else []
    if names != want:
        fail("%s: rows %s, expected %s" % (model, names, want))
    for r in mine:
        for key in ("bytes", "first_image_s", "fps_median", "prepare_s"):
            if r["row"] == "source mesh" and key in ("prepare_s", "first_image_s"):
                continue
            if not number(r, key) > 0:
                fail("%s/%s: %s is %s" % (model, r["row"], key, r[key]))
    slim = mine[0]
    if not number(slim, "nodes") > 0:
        fail(model + ": the slim row has no nodes")
    mc = [r for r in mine if r["kind"] == "marching cubes"]
    tris = [number(r, "triangles") for r in mc]
    if not all(b > 2.5 * a for a, b in zip(tris, tris[1:])):
        fail("%s: triangles do not grow about 4x with the resolution: %s" % (model, tris))
    ok("%s: triangles %s grow with the resolution" % (model, tris))
    for key in ("depth_error_median", "normal_error_median_deg"):
        values = [number(r, key) for r in mc]
        if not all(b < a for a, b in zip(values, values[1:])):
            fail("%s: %s does not decrease with the resolution: %s" % (model, key, values))
        ok("%s: %s %s decreases with the resolution" % (model, key, values))
    if has_mesh:
        values = [number(r, "distance_to_mesh_q99") for r in mc]
        if not all(b < a for a, b in zip(values, values[1:])):
            fail("%s: distance to the mesh does not decrease: %s" % (model, values))
        # The source mesh against its own 2x render, and its distance to itself: ~0.
        source = mine[-1]
        if not number(source, "distance_to_mesh_q99") < 1e-4:
            fail("%s: the source mesh is %s from itself" % (model, source["distance_to_mesh_q99"]))
        # The fitted tree is close to the mesh (fit tolerance 1e-3 of the diagonal).
        if not number(slim, "distance_to_mesh_q99") < 0.01:
            fail("%s: the tree is %s from the mesh" % (model, slim["distance_to_mesh_q99"]))
        ok("%s: distances to the mesh: mc %s, tree %s, mesh %s" % (
            model, values, slim["distance_to_mesh_q99"], source["distance_to_mesh_q99"]))
    else:
        for r in mine:
            if r["distance_to_mesh_q99"] != "":
                fail("%s: a distance to a mesh that does not exist" % model)
    # The meshes' errors are small against the surface they sample (a wrong camera or
    # depth conversion gives errors of the order of the diagonal).
    if not number(mc[-1], "depth_error_median") < 0.01:
        fail("%s: median depth error at %d cells: %s" % (model, RESOLUTIONS[-1], mc[-1]["depth_error_median"]))
    for suffix in ("error-vs-bytes", "fps-vs-bytes", "first-image", "view0", "view1", "zoom"):
        path = os.path.join(outdir, "%s-%s.png" % (model, suffix))
        if not os.path.isfile(path):
            fail(path + " is missing")
        dims, std, colours = png_stats(path)
        if std < 5 or colours < 50:
            fail("%s is blank (std %.1f, %d colours)" % (path, std, colours))
        ok("%s: %dx%d, %d colours" % (os.path.basename(path), dims[0], dims[1], colours))
    if os.path.isfile(os.path.join(outdir, model + "-view2.png")):
        fail(model + ": a third view with --views 2")


def run(slim, outdir, tree):
    os.makedirs(outdir, exist_ok=True)
    ring = os.path.join(outdir, "ring.ply")
    make_torus_mesh(ring)
    out = os.path.join(outdir, "report")
    # --no-sharp: the ring is smooth (the default fit gives it a few sharp nodes, whose
    # arrays would make the tree bigger than the mesh, so there would be no decimated row).
    cmd = [slim, "compare", tree, ring, "-o", out, "--resolutions",
           ",".join(str(r) for r in RESOLUTIONS), "--size", "128x128", "--views", "2",
           "--frames", "2", "--warmup", "1", "--max-seconds", "1", "--no-sharp"]
    done = subprocess.run(cmd, capture_output=True, text=True, check=False)
    sys.stdout.write(done.stdout)
    sys.stdout.write(done.stderr)
    if done.returncode != 0:
        fail("slim compare exited with %d" % done.returncode)
    for line in ("slim compare: torus: mc 32:", "slim compare: ring: decimated",
                 "slim compare: ring: source mesh:", "slim compare: torus: plots and pictures written"):
        if line not in done.stderr:
            fail("no progress line " + line)
    rows = read_rows(out)
    check_model(out, rows, "torus", False)
    check_model(out, rows, "ring", True)
    with open(os.path.join(out, "report.md")) as f:
        md = f.read()
    for text in ("## torus", "## ring", "| mc 64 ", "| decimated ", "vtkSLIMPolygonizer",
                 "GL renderer:", "the SLIM surface itself", "the source mesh (smooth vertex normals)",
                 "](torus-zoom.png)", "](ring-error-vs-bytes.png)"):
        if text not in md:
            fail("report.md lacks " + repr(text))
    if not os.path.isfile(os.path.join(out, "ring.slim2t")):
        fail("the smooth fit of the ring is not kept as ring.slim2t")
    check_sharp_default(slim, outdir, ring)
    ok("report.md has both models, their tables, references and pictures")


def check_sharp_default(slim, outdir, ring):
    """The default fit (sharp nodes on): a tree with sharp nodes is kept as .vtp, which holds
    them, and the report says so; one without any as .slim2t."""
    out = os.path.join(outdir, "report-default")
    cmd = [slim, "compare", ring, "-o", out, "--resolutions", "32", "--size", "64x64",
           "--views", "1", "--frames", "1", "--warmup", "0", "--max-seconds", "1",
           "--no-decimate"]
    done = subprocess.run(cmd, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        fail("slim compare (default fit) exited with %d:\n%s" % (done.returncode, done.stderr))
    sharp = "sharp) written to" in done.stderr
    with open(os.path.join(out, "report.md")) as f:
        md = f.read()
    if sharp != os.path.isfile(os.path.join(out, "ring.vtp")) or \
            sharp == os.path.isfile(os.path.join(out, "ring.slim2t")):
        fail("default fit: sharp nodes %s, but the files are %s" % (sharp, os.listdir(out)))
    if sharp != ("so the tree is kept as .vtp (.slim2t cannot hold them)" in md):
        fail("default fit: the report does not say how the tree is kept")
    ok("default fit of the ring: %s" % ("sharp nodes, kept as ring.vtp" if sharp
                                         else "no sharp node, kept as ring.slim2t"))


def decimated(outdir):
    rows = read_rows(os.path.join(outdir, "report"))
    models = sorted(set(r["model"] for r in rows))
    for model in models:
        mine = {r["row"]: r for r in rows if r["model"] == model}
        if "decimated" not in mine:
            fail(model + ": no decimated row")
        tree, mesh = number(mine["slim"], "bytes"), number(mine["decimated"], "bytes")
        if abs(mesh - tree) > 0.1 * tree:
            fail("%s: decimated mesh %d bytes, tree %d bytes: not within 10%%" % (model, mesh, tree))
        if not number(mine["decimated"], "triangles") > 0:
            fail(model + ": the decimated mesh has no triangle")
        ok("%s: decimated mesh %d bytes, tree %d bytes (%+.1f%%)" % (model, mesh, tree, 100 * (mesh / tree - 1)))


if __name__ == "__main__":
    if len(sys.argv) == 5 and sys.argv[1] == "run":
        run(sys.argv[2], sys.argv[3], sys.argv[4])
    elif len(sys.argv) == 3 and sys.argv[1] == "decimated":
        decimated(sys.argv[2])
    else:
        fail("usage: check_compare.py run SLIM OUTDIR TREE | decimated OUTDIR")
