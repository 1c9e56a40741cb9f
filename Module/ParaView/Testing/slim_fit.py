"""Fit an oriented point cloud with the SLIM ParaView plugin's proxies (pvbatch).

    pvbatch slim_fit.py --plugin SLIMParaView.so --input POINTS -o TREE.vtp

Creates the proxies a user meets on the way from points to a tree: the point cloud reader
and `SLIM Fit` (whose MaximumFitPoints is a vtkIdType setter); writes the tree and prints
its node count (the render tests draw trees). Exit 1 with one line on
any failure (the caller also checks the log for XML elements ParaView could not create).
"""
import argparse
import sys

from paraview.simple import LoadPlugin, SaveData


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--plugin", required=True)
    p.add_argument("--input", required=True)
    p.add_argument("-o", "--output", required=True)
    a = p.parse_args()
    LoadPlugin(a.plugin, remote=False, ns=globals())
    points = SLIMPointCloudReader(FileName=a.input)  # noqa: F821 (defined by LoadPlugin)
    points.UpdatePipeline()
    count = points.GetDataInformation().GetNumberOfPoints()
    if count == 0:
        raise RuntimeError("%s: no points read" % a.input)
    fit = SLIMFit(Input=points)  # noqa: F821
    if fit.MaximumFitPoints != 4096:
        raise RuntimeError("SLIM Fit's MaximumFitPoints is %s, expected the default 4096"
                           % fit.MaximumFitPoints)
    fit.MaximumFitPoints = 100000
    fit.UpdatePipeline()
    nodes = fit.GetDataInformation().GetNumberOfPoints()
    if nodes < 10:
        raise RuntimeError("SLIM Fit gave %d nodes for %d points" % (nodes, count))
    SaveData(a.output, proxy=fit)
    print("slim_fit: %d points -> %d nodes, written to %s" % (count, nodes, a.output))


if __name__ == "__main__":
    # No sys.exit on success: pvbatch finalizes MPI after the script returns.
    try:
        main()
    except Exception as e:  # one line, not a traceback
        print("FAIL: %s" % e)
        sys.exit(1)
