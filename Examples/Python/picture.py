# SPDX-License-Identifier: GPL-3.0-or-later
"""The one rendering step the Python examples share: a renderer, off screen, to a PNG.

Import this module before creating any renderer: it loads the OpenGL2 backend, without
which VTK's object factory hands out renderers that draw nothing (a black picture)."""
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkWindowToImageFilter


def write_png(renderer, path, size=(900, 700), reset_camera=True):
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(*size)
    window.AddRenderer(renderer)
    if reset_camera:
        renderer.ResetCamera()
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    png = vtkPNGWriter()
    png.SetFileName(path)
    png.SetInputConnection(grab.GetOutputPort())
    png.Write()
