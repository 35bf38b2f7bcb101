#------------------------------------------------------------------------------
# emParticleFoam tutorial rve: Fig. 7 in ParaView, the particles of a case
# as spheres sized by their radius and coloured by v1, the box outlined.
# Copyright (C) 2026 emParticleFoam authors. GPL-3.0-or-later.
#
#   paraview --script=fig7.py             the view, interactively (case6)
#   pvbatch fig7.py [CASE] --frames DIR   one PNG per written time, off
#                                         screen (Allrun: under xvfb-run)
#
# The spheres are drawn at SCALE times the particle radius (R = 1 mm in a
# 2 m box would be under a pixel); their sizes keep the radii's ratios.
#------------------------------------------------------------------------------
import os
import sys

from paraview import servermanager
from paraview.simple import (
    ColorBy, GetActiveViewOrCreate, GetColorTransferFunction,
    GetScalarBar, Glyph, OpenFOAMReader, Outline, Render, SaveScreenshot,
    Show, Text, UpdatePipeline, ExtractBlock)

SCALE = 8           # sphere radius / particle radius
VRANGE = None       # v1 colour range [-VRANGE, VRANGE] m/s; None: the
                    # largest |v1| of the times shown
SIZE = [1000, 620]  # frame size [px]

args = [a for a in sys.argv[1:] if a]
frames = None
if '--frames' in args:
    i = args.index('--frames')
    frames = args[i + 1]
    del args[i:i + 2]
here = os.path.dirname(os.path.abspath(__file__)) if '__file__' in globals() \
    else os.getcwd()
case = os.path.abspath(args[0] if args else os.path.join(here, 'case6'))
foam = os.path.join(case, os.path.basename(case) + '.foam')
if not os.path.exists(foam):
    open(foam, 'w').close()     # the reader opens a case by any .foam file

reader = OpenFOAMReader(FileName=foam)
reader.MeshRegions = ['internalMesh', 'lagrangian/emCloud']
reader.CellArrays = []
# The written times after the start (the start time holds no cloud: it
# is injected from constant/emCloudProperties)
times = [t for t in reader.TimestepValues if t > 0]
if frames is not None and not times:
    sys.exit('fig7.py: %s has no written time after 0' % case)
if VRANGE is None:
    VRANGE = 0
    for t in times:
        reader.UpdatePipeline(t)
        data = servermanager.Fetch(reader)
        it = data.NewIterator()
        it.InitTraversal()
        while not it.IsDoneWithTraversal():
            if it.GetCurrentMetaData().Get(data.NAME()) == 'emCloud':
                U = it.GetCurrentDataObject().GetPointData().GetArray('U')
                if U is not None:
                    lo, hi = U.GetRange(0)
                    VRANGE = max(VRANGE, abs(lo), abs(hi))
            it.GoToNextItem()
    VRANGE = VRANGE or 1

view = GetActiveViewOrCreate('RenderView')
# A written time before anything is shown: the reader's output at a time
# it does not list (the view's 0) lacks the cloud, and a later request of
# the first time would reuse it
view.ViewTime = times[0] if times else 0
view.ViewSize = SIZE
view.Background = [1, 1, 1]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
view.OrientationAxesVisibility = 1

# The box: the outline of the fluid mesh
mesh = ExtractBlock(Input=reader, Selectors=['/Root/internalMesh'])
box = Show(Outline(Input=mesh), view)
box.AmbientColor = box.DiffuseColor = [0.2, 0.2, 0.2]
box.LineWidth = 1.5

# The particles: a sphere per particle, radius SCALE R, coloured by v1
cloud = ExtractBlock(Input=reader, Selectors=['/Root/lagrangian/emCloud'])
spheres = Glyph(Input=cloud, GlyphType='Sphere')
spheres.ScaleArray = ['POINTS', 'R']
spheres.ScaleFactor = 2*SCALE       # the glyph sphere has radius 0.5
spheres.OrientationArray = ['POINTS', 'No orientation array']
spheres.GlyphMode = 'All Points'
spheres.GlyphType.ThetaResolution = 12
spheres.GlyphType.PhiResolution = 8
shown = Show(spheres, view)
ColorBy(shown, ('POINTS', 'U', 'X'))
lut = GetColorTransferFunction('U')
lut.ApplyPreset('Cool to Warm', True)
lut.VectorMode = 'Component'
lut.VectorComponent = 0
lut.AutomaticRescaleRangeMode = 'Never'
lut.RescaleTransferFunction(-VRANGE, VRANGE)
shown.SetScalarBarVisibility(view, True)
bar = GetScalarBar(lut, view)
bar.Title = 'v1 [m/s]'
bar.ComponentTitle = ''
bar.TitleColor = bar.LabelColor = [0, 0, 0]
bar.RangeLabelFormat = '%-#.3g'

label = Text(Text='')
text = Show(label, view)
text.Color = [0, 0, 0]
text.FontSize = 14
text.WindowLocation = 'Upper Left Corner'



def show(t):
    view.ViewTime = t
    UpdatePipeline(time=t, proxy=spheres)
    label.Text = ('%s, t = %g s: particles coloured by v1 (spheres %g x '
                  'their radius)' % (os.path.basename(case), t, SCALE))
    Render(view)
    # Looking at the 2 x 1 x 1 box from the front, above and to the side
    # (set after the first render, which places the camera of its own)
    view.CameraPosition = [3.4, -2.6, 2.0]
    view.CameraFocalPoint = [1.0, 0.5, 0.42]
    view.CameraViewUp = [0, 0, 1]
    view.CameraViewAngle = 30
    Render(view)


if frames is None:
    show(times[-1] if times else 0)     # interactive: the last time
else:
    os.makedirs(frames, exist_ok=True)
    for t in times:
        show(t)
        out = os.path.join(frames, 'fig7-t%g.png' % t)
        SaveScreenshot(out, view, ImageResolution=SIZE, CompressionLevel='9')
        print('fig7.py: ' + out)
