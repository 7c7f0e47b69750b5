# SPDX-License-Identifier: GPL-3.0-or-later
"""Faithful: provably faithful reconstruction and meshing filters for VTK.

    from faithful import vtkNoisyCurveReconstruction
"""
# VTK's own modules first, so that the wrapped base classes are registered.
import vtkmodules.vtkCommonCore  # noqa: F401
import vtkmodules.vtkCommonDataModel  # noqa: F401
import vtkmodules.vtkCommonExecutionModel  # noqa: F401

from .FaithfulFilters import *  # noqa: F401,F403

__version__ = "0.1.0"
