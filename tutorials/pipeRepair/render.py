#------------------------------------------------------------------------------
# emParticleFoam tutorial pipeRepair: the deposition map on the pipe wall,
# the wall patches coloured by the particles deposited per face
# (depositedNumber) at the last written time, seen from below (the
# magnet's side), the damaged zone outlined.
# Copyright (C) 2026 emParticleFoam authors. GPL-3.0-or-later.
#
#   pvbatch render.py CASE OUT.png      (Allrun: under xvfb-run)
#------------------------------------------------------------------------------
import os
import sys

from paraview.simple import (
    ColorBy, ExtractBlock, FeatureEdges, GetActiveViewOrCreate,
    GetColorTransferFunction, GetScalarBar, OpenFOAMReader, Render,
    SaveScreenshot, Show, Text)

case = os.path.abspath(sys.argv[1])
out = sys.argv[2]
foam = os.path.join(case, 'case.foam')
if not os.path.exists(foam):
    open(foam, 'w').close()

reader = OpenFOAMReader(FileName=foam)
reader.MeshRegions = ['patch/wall', 'patch/damaged']
reader.CellArrays = ['depositedNumber']
times = [t for t in reader.TimestepValues if t > 0]
if not times:
    sys.exit('render.py: %s has no written time after 0' % case)

view = GetActiveViewOrCreate('RenderView')
view.ViewTime = times[-1]
view.ViewSize = [1400, 560]
view.Background = [1, 1, 1]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
view.OrientationAxesVisibility = 1

walls = Show(reader, view)
ColorBy(walls, ('CELLS', 'depositedNumber'))
lut = GetColorTransferFunction('depositedNumber')
lut.ApplyPreset('Viridis (matplotlib)', True)
walls.RescaleTransferFunctionToDataRange(False, True)
bar = GetScalarBar(lut, view)
bar.Title = 'particles deposited per face'
bar.ComponentTitle = ''
bar.Orientation = 'Horizontal'
bar.WindowLocation = 'Lower Center'
bar.TitleColor = bar.LabelColor = [0, 0, 0]
walls.SetScalarBarVisibility(view, True)

zone = ExtractBlock(Input=reader, Selectors=['/Root/boundary/damaged'])
edges = Show(FeatureEdges(Input=zone), view)
edges.AmbientColor = edges.DiffuseColor = [1, 0.2, 0.2]
edges.LineWidth = 3

title = Text(Text='pipeRepair: deposition at t = %g s, %s (seen from below;'
             ' flow left to right; red: the damaged zone)'
             % (times[-1], os.path.basename(case)))
t = Show(title, view)
t.Color = [0, 0, 0]
t.FontSize = 14
t.WindowLocation = 'Upper Center'

Render(view)            # a first render resets the camera: set it after
view.CameraPosition = [0.03, 0, -0.09]
view.CameraFocalPoint = [0.03, 0, 0]
view.CameraViewUp = [0, -1, 0]
view.CameraParallelProjection = 1
view.CameraParallelScale = 0.0125
Render(view)
SaveScreenshot(out, view, ImageResolution=view.ViewSize)
