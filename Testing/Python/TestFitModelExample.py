"""Examples/Python/fit_model.py end to end: it fits a generated torus (and the shared
bunny when ../shared is present), writes the tree, and the tree it writes reads back
valid, sparse and accurate."""

import os
import re
import subprocess
import sys
import tempfile

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkslim.vtkSLIMCore import vtkSLIMTree

import slimtesting

EXAMPLE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Examples",
                       "Python", "fit_model.py")


def run_example(args):
    result = subprocess.run([sys.executable, EXAMPLE] + args, capture_output=True, text=True,
                            timeout=120)
    assert result.returncode == 0, "fit_model.py %s failed:\n%s%s" % (args, result.stdout,
                                                                    result.stderr)
    figures = dict(re.findall(r"^([a-zA-Z ]+):\s+(\S+)", result.stdout, re.M))
    return result.stdout, figures


def check_tree(path, points):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    tree = reader.GetOutput()
    problem = vtkSLIMTree.Check(tree)
    assert problem == "", "%s: invalid tree: %s" % (path, problem)
    assert vtkSLIMTree.IsOriented(tree), path + ": not marked oriented"
    leaves = vtkSLIMTree.GetNumberOfLeaves(tree)
    assert 1 < leaves < points / 4, "%s: %d leaves for %d points" % (path, leaves, points)
    return tree


def main():
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "torus.vtp")
        text, figures = run_example(["-o", out, "--points", "20000"])
        print(text)
        assert os.path.exists(out), "no output written"
        tree = check_tree(out, 20000)
        assert int(figures["nodes"]) == tree.GetNumberOfPoints(), figures
        assert float(figures["RMS error"]) <= 1e-3, figures

        # The authors' formats cannot hold sharp nodes (on by default): -o .slim2t fits
        # without them and says so; --sharp with it is refused before anything is fitted.
        out = os.path.join(tmp, "torus.slim2t")
        result = subprocess.run([sys.executable, EXAMPLE, "-o", out, "--points", "3000"],
                                capture_output=True, text=True, timeout=120)
        assert result.returncode == 0, result.stdout + result.stderr
        assert "cannot hold sharp nodes: fitting without them" in result.stderr, result.stderr
        assert re.search(r"^leaves: +[0-9]+ \([0-9]+ linear, 0 sharp\)$", result.stdout,
                         re.M), result.stdout
        assert os.path.exists(out), "no .slim2t written"
        refused = os.path.join(tmp, "refused.slim2t")
        result = subprocess.run([sys.executable, EXAMPLE, "-o", refused, "--sharp"],
                                capture_output=True, text=True, timeout=120)
        assert result.returncode != 0 and "cannot hold sharp nodes" in result.stderr, result
        assert "nodes:" not in result.stdout and not os.path.exists(refused), result.stdout

        shared = slimtesting.shared_dir()
        bunny = shared and os.path.join(shared, "data", "models", "bunny_pts.xyz")
        if bunny and os.path.exists(bunny):
            out = os.path.join(tmp, "bunny.vtp")
            text, figures = run_example(["-i", bunny, "-o", out, "--tolerance", "2e-3"])
            print(text)
            check_tree(out, 34835)
            assert float(figures["RMS error"]) <= 2e-3, figures
        else:
            print("(../shared absent: the bunny part is skipped)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
