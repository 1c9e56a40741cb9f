"""Without a display, `import vtkslim` makes plain vtkRenderWindow() the headless EGL
window and vtkRenderWindowInteractor() one that needs no display (issue #16, item 7):
before, the first aborted (exit 134) and an interactor on the EGL window crashed (139).
The check runs in a child process with DISPLAY unset, so that a crash is a failure of
this test rather than of the test runner."""
import os
import subprocess
import sys

CHILD = r"""
import sys
import vtkslim
from vtkmodules.vtkRenderingCore import (vtkActor, vtkRenderWindow,
                                         vtkRenderWindowInteractor, vtkRenderer)
import vtkmodules.vtkInteractionStyle  # noqa: F401
from vtkslim.vtkSLIMIO import vtkSLIMReader
from vtkslim.vtkSLIMRendering import vtkSLIMMapper

win = vtkRenderWindow()
win.SetSize(64, 48)
reader = vtkSLIMReader()
reader.SetFileName(sys.argv[1])
mapper = vtkSLIMMapper()
mapper.SetInputConnection(reader.GetOutputPort())
actor = vtkActor()
actor.SetMapper(mapper)
ren = vtkRenderer()
ren.AddActor(actor)
win.AddRenderer(ren)
iren = vtkRenderWindowInteractor()
iren.SetRenderWindow(win)
iren.Initialize()
win.Render()
iren.Start()  # returns at once: no event loop without a display
print(win.GetClassName(), iren.GetClassName(), mapper.GetNumberOfDrawnNodes())
"""


def main():
    tree = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Data",
                        "torus.vtp")
    env = dict(os.environ)
    env.pop("DISPLAY", None)
    env.pop("SLIM_GL_BACKEND", None)
    run = subprocess.run([sys.executable, "-c", CHILD, tree], env=env,
                         capture_output=True, text=True, timeout=120)
    print(run.stdout, run.stderr, sep="")
    if run.returncode != 0:
        print("FAILED: the headless script exited %d" % run.returncode)
        return 1
    words = run.stdout.split()
    ok = (len(words) >= 3 and words[-3] == "vtkSLIMEGLRenderWindow"
          and words[-2] == "vtkGenericRenderWindowInteractor" and int(words[-1]) > 0)
    if not ok:
        print("FAILED: expected the EGL window, the generic interactor and drawn nodes")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
