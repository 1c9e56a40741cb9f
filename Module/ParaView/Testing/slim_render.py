"""Render a SLIM tree with the SLIM ParaView plugin (pvbatch, or pvpython against pvserver).

    pvbatch slim_render.py --plugin SLIMParaView.so --input TREE -o OUT.png [options]
    pvpython slim_render.py --url cs://localhost:11111 ... (renders on the server)

The image is rendered on the server side (RemoteRenderThreshold 0: IceT compositing on
several ranks). With --frames N it renders N frames (the camera turning a little) and
prints the mean wall time of a frame. Exit 1 with one line on any failure.
"""
import argparse
import sys
import time

from paraview import servermanager
from paraview.simple import (Connect, CreateView, GetActiveCamera, LoadPlugin, Render,
                             SaveScreenshot, Show)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--plugin", required=True)
    p.add_argument("--input", required=True)
    p.add_argument("-o", "--output", required=True)
    p.add_argument("--url", help="pvserver to connect to (cs://host:port)")
    p.add_argument("--size", default="200x200")
    p.add_argument("--azimuth", type=float, default=0.0)
    p.add_argument("--elevation", type=float, default=0.0)
    p.add_argument("--zoom", type=float, default=1.0)
    p.add_argument("--display-mode", type=int, default=0)
    p.add_argument("--blend-mode", type=int, default=0)
    p.add_argument("--hits-gate", type=float, help="the blend of hits' gate (SLIMHitsBlendGate)")
    p.add_argument("--no-clip", action="store_true")
    p.add_argument("--color-by", default="", help="point array to colour by (e.g. SLIMGhost)")
    p.add_argument("--measure", action="store_true", help="measure the mapper's passes")
    p.add_argument("--frames", type=int, default=1)
    p.add_argument("--balance", choices=["leaves", "area", "view"], default="view",
                   help="what the partition balances besides leaves: nothing, support area, "
                   "or the projected area from the camera (re-partitions once it is set)")
    a = p.parse_args()
    w, h = (int(v) for v in a.size.split("x"))

    if a.url:
        host, port = a.url.replace("cs://", "").split(":")
        if not Connect(host, int(port)):
            raise RuntimeError("cannot connect to %s" % a.url)
    # Both sides: the client needs the proxies' XML, the server ranks the classes.
    LoadPlugin(a.plugin, remote=False, ns=globals())
    if servermanager.ActiveConnection.IsRemote():
        LoadPlugin(a.plugin, remote=True, ns=globals())
    reader = SLIMTreeReader(FileName=a.input,  # noqa: F821 (defined by LoadPlugin)
                            BalanceMode=0 if a.balance == "leaves" else 1)
    reader.UpdatePipeline()
    if reader.GetDataInformation().GetNumberOfPoints() == 0:
        raise RuntimeError("%s: no nodes read" % a.input)

    view = CreateView("RenderView")
    view.ViewSize = [w, h]
    view.RemoteRenderThreshold = 0  # render on the server: IceT on several ranks
    view.OrientationAxesVisibility = 0
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.Background = [0.1, 0.1, 0.15]
    display = Show(reader, view)
    display.SetRepresentationType("SLIM Surface")
    display.SLIMDisplayMode = a.display_mode
    display.SLIMBlendMode = a.blend_mode
    if a.hits_gate is not None:
        display.SLIMHitsBlendGate = a.hits_gate
    display.SLIMClipToRegion = 0 if a.no_clip else 1
    display.SLIMMeasurePasses = 1 if a.measure else 0
    if a.color_by:
        display.ColorArrayName = ["POINTS", a.color_by]
        from paraview.simple import GetColorTransferFunction
        lut = GetColorTransferFunction(a.color_by)
        lut.RescaleTransferFunction(0.0, 2.0)
        display.LookupTable = lut
    else:
        display.ColorArrayName = ["POINTS", ""]
        display.DiffuseColor = [0.9, 0.75, 0.6]
    Render(view)  # paraview.simple resets the camera on a view's first render
    # The same camera on any number of ranks: from the bounds of the whole tree's node
    # centres (the data information merges the pieces'), not from the props, whose bounds
    # depend on the pieces' ghosts.
    view.ResetCamera(*reader.GetDataInformation().GetBounds())
    camera = GetActiveCamera()
    camera.Azimuth(a.azimuth)
    camera.Elevation(a.elevation)
    camera.Zoom(a.zoom)
    if a.balance == "view":
        # Partition for this camera: each rank's share of the projected support area (the
        # fragments it shades) and of the leaves balanced; the reader runs again.
        reader.BalanceMode = 2
        reader.BalanceViewPoint = list(camera.GetPosition())
    Render(view)
    if a.frames > 1:
        start = time.perf_counter()
        for _ in range(a.frames):
            camera.Azimuth(0.5)
            Render(view)
        elapsed = (time.perf_counter() - start) / a.frames
        camera.Azimuth(-0.5 * a.frames)
        print("frame_ms %.2f" % (1000.0 * elapsed))
    SaveScreenshot(a.output, view, ImageResolution=[w, h])
    print("wrote %s" % a.output)


if __name__ == "__main__":
    try:
        main()
    except Exception as e:  # one line, non-zero exit
        print("slim_render: %s" % e, file=sys.stderr)
        sys.exit(1)
