"""vtkslim.compare (`slim compare` from Python) and Examples/Python/compare_surfaces.py on
the project's torus tree at small sizes: the rows come back as numbers, the files are
there, bad input raises CompareError with the tool's one line."""
import os
import subprocess
import sys
import tempfile

import vtkslim.compare

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
TREE = os.path.join(SOURCE, "Data", "torus.vtp")


def main():
    build = os.environ.get("SLIM_BUILD_DIR")
    if build and not os.environ.get("SLIM_EXECUTABLE"):
        os.environ["SLIM_EXECUTABLE"] = os.path.join(build, "bin", "slim")
    out = tempfile.mkdtemp(prefix="slim-compare-")
    lines = []
    result = vtkslim.compare.compare(TREE, out, resolutions=(32, 64), size=(96, 96), views=1,
                                     frames=2, warmup=1, progress=lines.append)
    rows = result.rows_of("torus")
    assert [r["row"] for r in rows] == ["slim", "mc 32", "mc 64", "decimated"], rows
    assert rows[0]["nodes"] == 780 and rows[0]["bytes"] > 0, rows[0]
    assert rows[1]["triangles"] < rows[2]["triangles"], rows
    assert rows[2]["depth_error_median"] < rows[1]["depth_error_median"], rows
    assert rows[0]["distance_to_mesh_q99"] is None  # a tree: no source mesh
    assert any("slim compare: torus: mc 64:" in l for l in lines), lines
    assert os.path.isfile(result.report) and os.path.isfile(result.csv)
    names = [os.path.basename(p) for p in result.images()]
    assert "torus-error-vs-bytes.png" in names and "torus-zoom.png" in names, names
    print("ok: vtkslim.compare: %d rows, %d images" % (len(rows), len(names)))

    try:
        vtkslim.compare.compare(TREE, out, resolutions=(0,))
    except vtkslim.compare.CompareError as e:
        assert str(e) == "--resolutions: must be an integer in [4, 4096], got 0", str(e)
    else:
        raise AssertionError("a resolution of 0 was taken")
    try:
        vtkslim.compare.compare(os.path.join(out, "missing.slim2t"), out)
    except vtkslim.compare.CompareError as e:
        assert "missing.slim2t" in str(e), str(e)
    else:
        raise AssertionError("a missing model was taken")
    print("ok: bad input raises CompareError")

    example = os.path.join(SOURCE, "Examples", "Python", "compare_surfaces.py")
    run = subprocess.run([sys.executable, example, TREE, "-o", os.path.join(out, "example"),
                          "--resolutions", "32", "--size", "64x64", "--views", "1"],
                         capture_output=True, text=True, check=False)
    assert run.returncode == 0, run.stderr
    assert "torus: tree 780 nodes" in run.stdout and "mc 32" in run.stdout, run.stdout
    print("ok: Examples/Python/compare_surfaces.py")


if __name__ == "__main__":
    main()
