"""Render-window helpers shared by the examples, the tests and scripts."""

import argparse

from . import vtkSLIMRendering


class ImageSizeError(ValueError, argparse.ArgumentTypeError):
    """A malformed image size; argparse prints its message as the option's error."""


def default_backend():
    """The backend used when none is named: $SLIM_GL_BACKEND, else x with a working
    DISPLAY, else egl."""
    return vtkSLIMRendering.vtkSLIMRenderWindowFactory.GetDefaultBackend()


def parse_image_size(text):
    """``"WxH"`` (also ``"wXh"``) as a tuple of two positive ints; usable as an argparse
    ``type=`` so that a bad ``--size`` is one clean error. Raises ImageSizeError (a
    ValueError) otherwise."""
    parts = str(text).strip().lower().split("x")
    try:
        width, height = (int(p) for p in parts)
    except ValueError:
        raise ImageSizeError("image size must be WxH with two whole numbers, got %r" % text) from None
    if width < 1 or height < 1:
        raise ImageSizeError("image size must be at least 1x1, got %r" % text)
    return width, height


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
