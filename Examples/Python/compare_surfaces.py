#!/usr/bin/python3
"""Compare the SLIM mapper with marching-cubes meshes of the same surface (`slim compare`)
and print, per model, bytes, frame rate and error of each row next to the tree's.

    . build/slim-env.sh
    /usr/bin/python3 Examples/Python/compare_surfaces.py Data/torus.vtp -o compare-out \\
        --resolutions 32,64,128 --size 256x256

MODEL is a SLIM tree file, or a mesh / point cloud (fitted first; a mesh is the truth).
The folder gets comparison.csv, report.md, the plots and the pictures.
"""

import argparse
import sys

import vtkslim.compare


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("models", nargs="+", metavar="MODEL")
    parser.add_argument("-o", "--output", required=True, help="folder for the report")
    parser.add_argument("--resolutions", default="64,128,256", help="cells across, e.g. 64,128")
    parser.add_argument("--size", default="256x256", help="WxH")
    parser.add_argument("--views", type=int, default=3)
    args = parser.parse_args()
    try:
        width, height = (int(v) for v in args.size.split("x"))
        resolutions = [int(r) for r in args.resolutions.split(",")]
    except ValueError:
        sys.exit("compare_surfaces.py: --size is WxH and --resolutions a list of integers")
    try:
        result = vtkslim.compare.compare(args.models, args.output, resolutions=resolutions,
                                         size=(width, height), views=args.views,
                                         progress=lambda line: print(line, file=sys.stderr))
    except vtkslim.compare.CompareError as e:
        sys.exit("compare_surfaces.py: %s" % e)
    for model in sorted(set(r["model"] for r in result.rows)):
        rows = result.rows_of(model)
        tree = rows[0]
        print("%s: tree %d nodes, %.0f KiB, %.1f fps" % (
            model, tree["nodes"], tree["bytes"] / 1024, tree["fps_median"]))
        for r in rows[1:]:
            print("  %-12s %9d triangles %8.0f KiB (%5.2fx the tree) %7.1f fps, "
                  "median depth error %.4f%% of the diagonal" % (
                      r["row"], r["triangles"], r["bytes"] / 1024, r["bytes"] / tree["bytes"],
                      r["fps_median"], 100 * r["depth_error_median"]))
    print("report: %s" % result.report)


if __name__ == "__main__":
    main()
