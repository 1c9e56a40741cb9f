"""`import vtkslim` with Debian's Python next to Debian's VTK: the package, its compiled
modules and the render-window helper are there and consistent."""

import sys

import vtkmodules.vtkCommonCore as vtk_core
import vtkslim
from vtkslim.vtkSLIMCore import vtkSLIMTree
from vtkslim.vtkSLIMRendering import vtkSLIMRenderWindowFactory


def main():
    assert vtkslim.__version__, "no version"
    assert vtkSLIMTree.GetSchemaVersion() == 2
    assert vtkSLIMTree.RadiusArrayName() == "Radius"
    names = list(vtkSLIMRenderWindowFactory.GetBackendNames())
    assert names == ["egl", "x", "osmesa"], names
    assert vtkSLIMRenderWindowFactory.NormalizeBackendName("x11") == "x"
    assert vtkSLIMRenderWindowFactory.NormalizeBackendName("bogus") == ""
    try:
        vtkslim.create_render_window("bogus")
    except RuntimeError as err:
        assert "unknown OpenGL backend" in str(err)
    else:
        raise AssertionError("a bogus backend was accepted")
    print("vtkslim %s with VTK %s: OK" % (vtkslim.__version__,
                                         vtk_core.vtkVersion.GetVTKVersion()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
