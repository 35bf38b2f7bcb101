#------------------------------------------------------------------------------
# emParticleFoam: open finished cases with ParaView's own OpenFOAM reader
# (vtkOpenFOAMReader, through pvpython) and check what a user would look at.
# Copyright (C) 2026 emParticleFoam authors. GPL-3.0-or-later.
#
#   pvpython readerTest.py SERIAL_CASE DECOMPOSED_CASE
#
# Each case folder holds <name>.foam, log.emParticleFoam and the solver's
# postProcessing/emParticleFoam/0/timeSeries.dat, from which the expected
# numbers are taken (write times on disk, particle count per time, number
# deposited). Prints one PASS/FAIL line per check and a closing line
# "readerTest: N passed, M failed"; exits 1 on any failure.
#------------------------------------------------------------------------------
import glob
import os
import re
import sys

from paraview import servermanager
from paraview.simple import OpenFOAMReader
from paraview.vtk.numpy_interface import dataset_adapter as dsa

CLOUD = 'emCloud'
PARTICLE_FIELDS = ['Q', 'R', 'U', 'c', 'gamma', 'id', 'rho']
FORCE_FIELDS = ['drag', 'lorentz', 'contact', 'nearField']
FLUID_FIELDS = ['U', 'p', 'particleForce']
DEPOSIT_FIELDS = ['depositedNumber', 'depositedMass', 'depositedNumberDensity',
                  'depositedMassDensity']
STICK_PATCH = 'walls'

passed = 0
failed = 0


def check(ok, what):
    global passed, failed
    if ok:
        passed += 1
        print('PASS: ' + what)
    else:
        failed += 1
        print('FAIL: ' + what)
    return ok


def writtenTimes(case, decomposed):
    """The time folders the solver wrote, as floats, sorted"""
    root = os.path.join(case, 'processor0') if decomposed else case
    times = []
    for d in os.listdir(root):
        try:
            t = float(d)
        except ValueError:
            continue
        if os.path.isdir(os.path.join(root, d)):
            times.append(t)
    return sorted(times)


def solverCounts(case):
    """Particle count of each time of the solver's time series (time to
    1e-9 s as key)"""
    counts = {}
    with open(os.path.join(case, 'postProcessing', 'emParticleFoam', '0',
                           'timeSeries.dat')) as f:
        for line in f:
            if line.startswith('#'):
                continue
            cols = line.split()
            counts[round(float(cols[0]), 9)] = int(float(cols[17]))
    return counts


def nearest(counts, t):
    """The count at the time series' time closest to t, if within the
    rounding of a time folder's name (timePrecision 6: up to 5e-6 relative);
    variable steps give times like 0.12230712..., named 0.122307"""
    if not counts:
        return None
    key = min(counts, key=lambda k: abs(k - t))
    return counts[key] if abs(key - t) <= 1e-5*max(abs(t), 1e-3) else None


def solverDeposited(case):
    """The number deposited at the end, from the log's last cloud line"""
    n = None
    with open(os.path.join(case, 'log.emParticleFoam')) as f:
        for line in f:
            m = re.search(r'Cloud %s: (\d+) particles, (\d+) escaped, '
                          r'(\d+) deposited' % CLOUD, line)
            if m:
                n = int(m.group(3))
    return n


def blocks(data):
    """Name -> dataset of every leaf of the reader's multiblock output"""
    out = {}
    it = data.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        name = it.GetCurrentMetaData().Get(data.NAME())
        out[name] = it.GetCurrentDataObject()
        it.GoToNextItem()
    return out


def pointArrays(ds):
    pd = ds.GetPointData()
    return [pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())]


def cellArrays(ds):
    cd = ds.GetCellData()
    return [cd.GetArrayName(i) for i in range(cd.GetNumberOfArrays())]


def openCase(case, decomposed):
    name = os.path.basename(case.rstrip('/'))
    reader = OpenFOAMReader(
        FileName=os.path.join(case, name + '.foam'), SkipZeroTime=0,
        CaseType='Decomposed Case' if decomposed else 'Reconstructed Case')
    # The time list is read again only on Refresh (the GUI's Reload)
    reader.SMProxy.InvokeCommand('Refresh')
    reader.UpdatePipelineInformation()
    return reader


def checkCase(case, decomposed):
    label = 'decomposed' if decomposed else 'serial'
    reader = openCase(case, decomposed)
    times = list(reader.TimestepValues)
    onDisk = writtenTimes(case, decomposed)
    check(len(onDisk) >= 3, '%s: the solver wrote %d times' % (label, len(onDisk)))
    check(len(times) == len(onDisk)
          and all(abs(a - b) < 1e-9 for a, b in zip(times, onDisk)),
          '%s: every write time listed (%s; on disk %s)' % (label, times, onDisk))

    regions = reader.GetProperty('MeshRegions').Available
    wanted = ['internalMesh', 'patch/' + STICK_PATCH, 'lagrangian/' + CLOUD]
    check(all(r in regions for r in wanted),
          '%s: regions %s offered (%s)' % (label, wanted, regions))
    reader.MeshRegions = wanted
    reader.CellArrays = reader.CellArrays.Available
    reader.LagrangianArrays = reader.LagrangianArrays.Available
    check(all(f in reader.CellArrays.Available for f in FLUID_FIELDS + DEPOSIT_FIELDS),
          '%s: fluid fields %s offered (%s)'
          % (label, FLUID_FIELDS + DEPOSIT_FIELDS, list(reader.CellArrays.Available)))
    lag = list(reader.LagrangianArrays.Available)
    check(all(f in lag for f in PARTICLE_FIELDS + FORCE_FIELDS),
          '%s: cloud fields %s offered (%s)' % (label, PARTICLE_FIELDS + FORCE_FIELDS, lag))

    counts = solverCounts(case)
    largest = dict((f, 0.0) for f in FORCE_FIELDS)
    for t in times:
        reader.UpdatePipeline(t)
        b = blocks(servermanager.Fetch(reader))
        mesh = b.get('internalMesh')
        fluid = FLUID_FIELDS if t > times[0] else ['U', 'p']
        check(mesh is not None and mesh.GetNumberOfCells() == 2000
              and all(f in cellArrays(mesh) for f in fluid),
              '%s t = %g: internal mesh, 2000 cells, %s' % (label, t, fluid))
        cloud = b.get(CLOUD)
        n = cloud.GetNumberOfPoints() if cloud else 0
        if t == times[0]:
            # The start time holds no cloud: the solver injects it from
            # constant/emCloudProperties and writes it from the first step
            check(n == 0, '%s t = %g: no cloud at the start time (%d read)'
                  % (label, t, n))
            continue
        expected = nearest(counts, t)
        if not check(cloud is not None and n == expected,
                     '%s t = %g: cloud read, %d particles (solver: %s)'
                     % (label, t, n, expected)):
            continue
        arrays = pointArrays(cloud)
        fields = PARTICLE_FIELDS + FORCE_FIELDS
        check(all(f in arrays
                  and cloud.GetPointData().GetArray(f).GetNumberOfTuples() == n
                  for f in fields),
              '%s t = %g: per-particle fields %s, %d values each (read: %s)'
              % (label, t, fields, n, arrays))
        pd = dsa.WrapDataObject(cloud).PointData
        for f in FORCE_FIELDS:
            if f in arrays and n:
                F = pd[f]
                if F.shape == (n, 3):
                    largest[f] = max(largest[f], float(abs(F).max()))
    for f in FORCE_FIELDS:
        check(largest[f] > 0, '%s: %s, a vector per particle, acts (largest '
              'component %g N)' % (label, f, largest[f]))

    # The last time: what a user would colour by
    reader.UpdatePipeline(times[-1])
    b = blocks(servermanager.Fetch(reader))
    mesh = dsa.WrapDataObject(b['internalMesh'])
    check(abs(mesh.CellData['particleForce']).max() > 0,
          '%s: the particles\' force on the fluid is not zero' % label)

    deposited = solverDeposited(case)
    patch = b.get(STICK_PATCH)
    if check(patch is not None and deposited is not None and deposited > 0,
             '%s: stick patch %s read, solver deposited %s'
             % (label, STICK_PATCH, deposited)):
        wall = dsa.WrapDataObject(patch)
        number = wall.CellData['depositedNumber']
        mass = wall.CellData['depositedMass']
        check(abs(number.sum() - deposited) < 1e-9,
              '%s: depositedNumber on %s sums to %g (solver: %d)'
              % (label, STICK_PATCH, number.sum(), deposited))
        check(mass.sum() > 0 and (mass[number == 0] == 0).all(),
              '%s: depositedMass %g kg, only where particles deposited'
              % (label, mass.sum()))
        for name, perFace in (('depositedNumberDensity', number),
                              ('depositedMassDensity', mass)):
            density = wall.CellData[name]
            check((density[perFace > 0] > 0).all()
                  and (density[perFace == 0] == 0).all(),
                  '%s: %s positive exactly where particles deposited'
                  % (label, name))
    return times


serial, decomposed = sys.argv[1], sys.argv[2]
checkCase(serial, False)
if check(os.path.isdir(os.path.join(decomposed, 'processor1'))
         and not glob.glob(os.path.join(decomposed, '0.[1-9]*')),
         'decomposed: the case holds processor folders only'):
    checkCase(decomposed, True)

print('readerTest: %d passed, %d failed' % (passed, failed))
sys.exit(1 if failed else 0)
