"""Render-window helpers shared by the examples, the tests and scripts."""

from . import vtkSLIMRendering


def default_backend():
    """The backend used when none is named: $SLIM_GL_BACKEND, else x with a working
    DISPLAY, else egl."""
    return vtkSLIMRendering.vtkSLIMRenderWindowFactory.GetDefaultBackend()


def create_render_window(backend="", size=(300, 300), multisamples=0):
    """An off-screen capable vtkRenderWindow for ``backend`` ("egl", "x", "osmesa" or
    "" for the default). Raises RuntimeError with the reason when the backend cannot
    give an OpenGL context here."""
    factory = vtkSLIMRendering.vtkSLIMRenderWindowFactory
    name = factory.NormalizeBackendName(backend or "")
    if not name:
        raise RuntimeError("unknown OpenGL backend %r (use egl, x or osmesa)" % backend)
    win = factory.CreateRenderWindow(name)
    if win is None:
        raise RuntimeError("the %s backend gives no OpenGL context here (see the error "
                           "above)" % (name if name != "auto" else default_backend()))
    win.SetSize(*size)
    win.SetMultiSamples(multisamples)
    win.SetOffScreenRendering(1)
    return win
