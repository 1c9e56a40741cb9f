"""Helpers for SLIM's Python tests: arguments and image comparison with VTK's metric."""

import argparse
import os
import sys

from vtkmodules.vtkTestingRendering import vtkTesting


def parse_args(argv=None):
    parser = argparse.ArgumentParser()
    parser.add_argument("-B", dest="baseline_dir", default=".", help="baseline folder")
    parser.add_argument("-T", dest="temp_dir", default=".", help="folder for failure images")
    parser.add_argument("-I", dest="interactive", action="store_true")
    return parser.parse_args(argv)


def compare_image(win, name, args, threshold=0.15):
    """Compare the window with <baseline_dir>/<name>.png (alternates <name>_1.png, ...)
    exactly as vtkRegressionTestImageThreshold does. Returns a process exit code; on
    failure the rendered and difference images are left in args.temp_dir."""
    baseline = os.path.join(args.baseline_dir, name + ".png")
    testing = vtkTesting()
    for arg in ("-V", baseline, "-T", args.temp_dir):
        testing.AddArgument(arg)
    testing.SetRenderWindow(win)
    result = testing.RegressionTest(threshold)
    if result != vtkTesting.PASSED:
        print("ERROR: image comparison with %s failed (see %s)" % (baseline, args.temp_dir),
              file=sys.stderr)
        return 1
    return 0


def shared_dir():
    """../shared beside the checkout (or $SLIM_SHARED_DIR), or None when absent."""
    path = os.environ.get("SLIM_SHARED_DIR") or os.path.join(
        os.path.dirname(__file__), "..", "..", "..", "shared")
    return path if os.path.isdir(path) else None


def skip(reason):
    print("SKIP: " + reason)
    sys.exit(125)
