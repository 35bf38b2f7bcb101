#------------------------------------------------------------------------------
# emParticleFoam tutorial mrFluid: the chains in ParaView, the particles of
# a case at its last written time as spheres coloured by x3, the cell
# outlined, seen along x2 (the field x3 is vertical, the wall moves along
# x1 to the right).
# Copyright (C) 2026 emParticleFoam authors. GPL-3.0-or-later.
#
#   pvbatch render.py CASE OUT.png      off screen (Allrun: under xvfb-run)
#------------------------------------------------------------------------------
import os
import sys

from paraview.simple import (
    Calculator, ColorBy, ExtractBlock, GetActiveViewOrCreate, Glyph, OpenFOAMReader,
    Outline, Render, SaveScreenshot, Show, Text)

case, out = os.path.abspath(sys.argv[1]), sys.argv[2]
foam = os.path.join(case, os.path.basename(case) + '.foam')
if not os.path.exists(foam):
    open(foam, 'w').close()     # the reader opens a case by any .foam file

reader = OpenFOAMReader(FileName=foam)
reader.MeshRegions = ['internalMesh', 'lagrangian/emCloud']
reader.CellArrays = []
times = [t for t in reader.TimestepValues if t > 0]
if not times:
    sys.exit('render.py: %s has no written time after 0' % case)
t = times[-1]
view = GetActiveViewOrCreate('RenderView')
view.ViewSize = [900, 900]
view.ViewTime = t
view.OrientationAxesVisibility = 1
view.Background = [1, 1, 1]

mesh = ExtractBlock(Input=reader, Selectors=['/Root/internalMesh'])
box = Show(Outline(Input=mesh), view)
box.DiffuseColor = [0, 0, 0]
box.AmbientColor = [0, 0, 0]

cloud = ExtractBlock(Input=reader, Selectors=['/Root/lagrangian/emCloud'])
height = Calculator(Input=cloud, ResultArrayName='x3', Function='coordsZ')
spheres = Glyph(Input=height, GlyphType='Sphere')
spheres.ScaleArray = ['POINTS', 'No scale array']
spheres.ScaleFactor = 0.1       # the particle diameter 2 R
spheres.GlyphMode = 'All Points'
spheres.GlyphType.ThetaResolution = 16
spheres.GlyphType.PhiResolution = 12
shown = Show(spheres, view)
ColorBy(shown, ('POINTS', 'x3'))
shown.RescaleTransferFunctionToDataRange(True)

label = Text(Text='%s, t = %g s: B along x3 (up), wall moving along x1'
             % (os.path.basename(case), t))
shownLabel = Show(label, view)
shownLabel.Color = [0, 0, 0]
shownLabel.FontSize = 14

view.CameraPosition = [0.5, -3.2, 0.5]
view.CameraFocalPoint = [0.5, 0.5, 0.5]
view.CameraViewUp = [0, 0, 1]
view.CameraParallelProjection = 1
view.CameraParallelScale = 0.62
Render(view)
SaveScreenshot(out, view, ImageResolution=[900, 900])
