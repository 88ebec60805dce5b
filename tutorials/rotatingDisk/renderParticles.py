"""Render a rotating-disk case like the paper's Fig. 2.

Usage: pvpython renderParticles.py CASE_DIR latest|TIME|animate

Reads VTK/<case>.pvd (written by vtkExport -fillAngle 36 after ligamentCount
with writeFields yes) and draws, side by side, the view down the disk axis
and an oblique view of the rim: the disk as a grey solid, the liquid
coloured by ligamentCount's structureType (film, ligament, drop, stray), the
inflow buffer as film, the computed sector's sides as thin grey lines, the
time (ms and t/T) and, in the view down the axis, a scale bar.
latest or TIME write <case>.png at the latest time or the one nearest TIME;
animate writes <case>.ogv, one frame per written time.
"""
import math
import os
import re
import sys

import numpy as np
import paraview.simple
from paraview import servermanager
from paraview.simple import (PVDReader, Threshold, Show, CreateView, CreateLayout,
                             AssignViewToLayout, GetColorTransferFunction,
                             GetScalarBar, GetAnimationScene, TrivialProducer,
                             GenerateSurfaceNormals, Line, Ruler, PythonAnnotation,
                             Text, Render, SaveScreenshot, SaveAnimation)
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

caseDir, which = sys.argv[1], sys.argv[2]
caseName = os.path.basename(os.path.normpath(os.path.abspath(caseDir)))
pvd = os.path.join(caseDir, "VTK", caseName + ".pvd")
if not os.path.isfile(pvd):
    sys.exit("renderParticles: no " + pvd + " (run vtkExport -fillAngle 36 first)")

# The structure classes of ligamentCount (LigamentCount.hpp) and their
# colours (Okabe-Ito, distinguishable with colour-blindness).
STRUCTURES = [(0, "film", [0.00, 0.45, 0.70]),
              (1, "ligament", [0.90, 0.62, 0.00]),
              (2, "drop", [0.80, 0.20, 0.17]),
              (3, "stray", [0.10, 0.10, 0.10])]
FILM_COLOUR = STRUCTURES[0][2]
DISK_COLOUR = [0.72, 0.72, 0.74]
SIDE_COLOUR = [0.55, 0.55, 0.55]
INK = [0.0, 0.0, 0.0]
IMAGE = (1800, 660)                 # pixels
AXIAL_WIDTH = 0.56                  # of the image, the view down the axis
SCALE_BAR = 0.005                   # [m]


def caseEntry(relPath, pattern):
    """The first number matching pattern in a case dictionary, or None."""
    path = os.path.join(caseDir, relPath)
    if not os.path.isfile(path):
        return None
    with open(path) as f:
        text = re.sub(r"//[^\n]*", "", f.read())
    m = re.search(pattern, text, re.S)
    return float(m.group(1)) if m else None


NUMBER = r"([-+0-9.eE]+)\s*;"
l0 = caseEntry("constant/sphProperties", r"\bparticleSpacing\s+" + NUMBER) or 1e-4
diskRpm = caseEntry("constant/sphProperties", r"\bsolidMotion\s*\{[^}]*\brpm\s+" + NUMBER)
diskAxisZ = caseEntry("constant/sphProperties",
                      r"\bsolidMotion\s*\{[^}]*\brotationAxis\s*\(\s*\S+\s+\S+\s+([-+0-9.eE]+)\s*\)")
rpm = caseEntry("system/ligamentCountDict", r"\brpm\s+" + NUMBER) or diskRpm
period = 60/abs(rpm) if rpm else None
sinkRadius = caseEntry("constant/sphProperties",
                       r"\btype\s+beyondRadius\s*;[^}]*\bradius\s+" + NUMBER)

reader = PVDReader(FileName=pvd)
reader.UpdatePipelineInformation()
times = list(reader.TimestepValues) or [0.0]
if which == "animate":
    t = times[0]
elif which == "latest":
    t = times[-1]
else:
    t = min(times, key=lambda v: abs(v - float(which)))
reader.UpdatePipeline(t)
if "structureType" not in reader.PointData.keys():
    sys.exit("renderParticles: " + pvd + " has no structureType: run ligamentCount"
             " (writeFields yes in system/ligamentCountDict) before vtkExport")


def select(source, array, value):
    f = Threshold(Input=source)
    f.Scalars = ["POINTS", array]
    try:
        f.LowerThreshold, f.UpperThreshold = value, value
    except AttributeError:
        f.ThresholdRange = [value, value]
    return f


# The disk's extent, from its particles (kind 1, with the periodic copies):
# radii and the angles of the window the copies fill.
disk = select(reader, "kind", 1)
diskPoints = vtk_to_numpy(servermanager.Fetch(disk).GetPoints().GetData())
radius = np.hypot(diskPoints[:, 0], diskPoints[:, 1])
angle = np.arctan2(diskPoints[:, 1], diskPoints[:, 0])
rIn, rRim = radius.min() - 0.5*l0, radius.max() + 0.5*l0
zBottom, zTop = diskPoints[:, 2].min() - 0.5*l0, diskPoints[:, 2].max() + 0.5*l0
# The window is a whole number of sectors from angle 0 (vtkExport's copies).
sector = math.radians(caseEntry("constant/sphProperties", r"\brotationAngle\s+" + NUMBER)
                      or 360)
aStart = 0.0
aEnd = sector*max(1, round((angle.max() - angle.min())/sector))
rOut = sinkRadius or rRim + 10e-3
aMid = 0.5*(aStart + aEnd)
centre = np.array([math.cos(aMid), math.sin(aMid), 0.0])
side = np.array([-math.sin(aMid), math.cos(aMid), 0.0])


def diskSolid():
    """The disk over the window: a closed annular sector, its cross-section
    swept about the axis."""
    n = max(8, int(math.degrees(aEnd - aStart)*8))
    section = [(rIn, zTop), (rRim, zTop), (rRim, zBottom), (rIn, zBottom)]
    points = vtkPoints()
    for i in range(n + 1):
        a = aStart + (aEnd - aStart)*i/n
        for r, z in section:
            points.InsertNextPoint(r*math.cos(a), r*math.sin(a), z)
    faces = vtkCellArray()
    for i in range(n):
        for f in range(4):
            g = (f + 1) % 4
            faces.InsertNextCell(4, [4*i + f, 4*i + g, 4*(i + 1) + g, 4*(i + 1) + f])
    faces.InsertNextCell(4, [3, 2, 1, 0])
    faces.InsertNextCell(4, [4*n, 4*n + 1, 4*n + 2, 4*n + 3])
    solid = vtkPolyData()
    solid.SetPoints(points)
    solid.SetPolys(faces)
    # Built here, not in a ProgrammableSource, whose script would run in
    # this module's namespace and replace min, max and sum with numpy's.
    producer = TrivialProducer()
    producer.GetClientSideObject().SetOutput(solid)
    return GenerateSurfaceNormals(Input=producer, FeatureAngle=30)


def showSolid(view, source, colour):
    d = Show(source, view)
    d.ColorArrayName = [None, ""]
    d.AmbientColor = d.DiffuseColor = colour
    d.Specular = 0.2
    return d


def showParticles(view, source, colour=None):
    d = Show(source, view)
    d.SetRepresentationType("Point Gaussian")
    d.GaussianRadius = 0.5*l0
    # Flat discs: the structures read as areas of colour, and the image
    # stays small (shaded spheres triple the PNG).
    d.ShaderPreset = "Plain circle"
    if colour is None:
        d.ColorArrayName = ["POINTS", "structureType"]
        d.LookupTable = structureColours
    else:
        d.ColorArrayName = [None, ""]
        d.AmbientColor = d.DiffuseColor = colour
    return d


def showText(view, source, location, size, justification="Left"):
    d = Show(source, view)
    d.WindowLocation = location
    d.FontSize = size
    d.Color = INK
    d.Justification = justification
    return d


structureColours = GetColorTransferFunction("structureType")
structureColours.InterpretValuesAsCategories = 1
structureColours.Annotations = sum([[str(v), name] for v, name, _ in STRUCTURES], [])
structureColours.IndexedColors = sum([c for _, _, c in STRUCTURES], [])

liquid = select(reader, "kind", 0)
inflow = select(reader, "kind", 2)
solid = diskSolid()
# The computed sector's sides, drawn just under the disk's top face so
# that the liquid hides them.
sides = []
for a in (0.0, sector):
    ends = [[r*math.cos(a), r*math.sin(a), zTop - 0.2*l0] for r in (rIn, rOut)]
    sides.append(Line(Point1=ends[0], Point2=ends[1]))

clock = PythonAnnotation(Input=reader)
clock.Expression = ("'t = %%.2f ms,  t/T = %%.3f' %% (t_value*1e3, t_value/%r)" % period
                    if period else "'t = %.2f ms' % (t_value*1e3)")


def makeView(width):
    view = CreateView("RenderView")
    view.ViewSize = [int(width), IMAGE[1]]
    view.OrientationAxesVisibility = 0
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    view.Background = [1.0, 1.0, 1.0]
    view.ViewTime = t
    showSolid(view, solid, DISK_COLOUR)
    for s in sides:
        d = showSolid(view, s, SIDE_COLOUR)
        d.LineWidth = 1.0
    showParticles(view, liquid)
    showParticles(view, inflow, FILM_COLOUR)
    return view


# The cameras are placed below; the first render must not reset them.
paraview.simple._DisableFirstRenderCameraReset()
layout = CreateLayout("rotatingDisk")
axial = makeView(AXIAL_WIDTH*IMAGE[0])
oblique = makeView((1 - AXIAL_WIDTH)*IMAGE[0])
AssignViewToLayout(view=axial, layout=layout, hint=0)
layout.SplitHorizontal(0, AXIAL_WIDTH)
AssignViewToLayout(view=oblique, layout=layout, hint=2)

# Down the axis: the window's middle upwards, the rim to the liquid's
# reach framed with a margin.
axial.CameraParallelProjection = 1
# Below the disk's inner edge, a strip for the scale bar.
barAlong = rIn*math.cos(0.5*(aEnd - aStart)) - 1.5e-3
corners = [(r*math.cos(a - aMid), r*math.sin(a - aMid))
           for r in (rIn, rOut) for a in (aStart, aEnd)] + [(rOut, 0.0), (barAlong - 1e-3, 0)]
along = [c[0] for c in corners]
across = [c[1] for c in corners]
middle = 0.5*(min(along) + max(along))*centre + 0.5*(min(across) + max(across))*side
halfHeight = 0.5*(max(along) - min(along))
halfWidth = 0.5*(max(across) - min(across))
axial.CameraFocalPoint = list(middle)
axial.CameraPosition = list(middle + np.array([0, 0, 0.2]))
axial.CameraViewUp = list(centre)
axial.CameraParallelScale = 1.04*max(halfHeight, halfWidth*IMAGE[1]/(AXIAL_WIDTH*IMAGE[0]))

# Oblique: from above the disk and inside the rim, 50 degrees off the
# window's middle radius, looking out along the rim: the perspective shows
# the disk's thickness, the film on it and the liquid leaving it.
target = 0.5*(rIn + rOut)*centre
look = math.radians(50)
elevation = math.radians(35)
direction = (math.cos(elevation)*(-math.cos(look)*centre + math.sin(look)*side)
             + np.array([0, 0, math.sin(elevation)]))
oblique.CameraFocalPoint = list(target)
oblique.CameraPosition = list(target + 3.1*(rOut - rIn)*direction)
oblique.CameraViewUp = [0, 0, 1]
oblique.CameraViewAngle = 30

# The scale bar, in the view down the axis (parallel: true to scale),
# under the disk.
barStart = barAlong*centre - 0.5*SCALE_BAR*side
bar = Ruler(Point1=list(barStart), Point2=list(barStart + SCALE_BAR*side))
barDisplay = Show(bar, axial)
barDisplay.Scale = 1e3
barDisplay.LabelFormat = "%.0f mm"
barDisplay.Graduation = 1e-3
barDisplay.AxisLineWidth = 3.0
barDisplay.AxisColor = INK
barDisplay.Color = INK
barDisplay.FontSize = 22

caption = ("grey lines: the computed sector\nits periodic copies fill %.0f deg"
           % math.degrees(aEnd - aStart))
if diskRpm and diskAxisZ:
    # Seen from +z, as the view down the axis is.
    caption += "\ndisk: %g rpm, %s" % (abs(diskRpm), "anticlockwise"
                                       if diskRpm*diskAxisZ > 0 else "clockwise")
showText(axial, Text(Text="(a) down the disk axis"), "Upper Left Corner", 24)
showText(axial, Text(Text=caption), "Lower Right Corner", 18, "Right")
showText(oblique, Text(Text="(b) oblique view"), "Upper Left Corner", 24)
showText(oblique, clock, "Upper Right Corner", 24)

legend = GetScalarBar(structureColours, axial)
legend.Title = "structure"
legend.ComponentTitle = ""
legend.HorizontalTitle = 1
legend.TitleColor = INK
legend.TitleFontSize = 22
legend.Orientation = "Vertical"
legend.WindowLocation = "Lower Left Corner"
legend.TextPosition = "Ticks left/bottom, annotations right/top"
legend.DrawTickMarks = 0
legend.LabelColor = INK
legend.LabelFontSize = 22
legend.ScalarBarLength = 0.22
legend.ScalarBarThickness = 20
legend.Visibility = 1

resolution = list(IMAGE)
if which == "animate":
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    movie = os.path.join(caseDir, caseName + ".ogv")
    SaveAnimation(movie, layout, ImageResolution=resolution, FrameRate=5, Quality=2)
    print("Wrote %s: %d frames, t = %g to %g s" % (movie, len(times), times[0], times[-1]))
else:
    Render(axial)
    Render(oblique)
    png = os.path.join(caseDir, caseName + ".png")
    SaveScreenshot(png, layout, ImageResolution=resolution, CompressionLevel="9")
    print("Wrote %s at t = %g s%s" % (png, t, " (t/T = %.3f)" % (t/period) if period else ""))
