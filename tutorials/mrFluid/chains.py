#!/usr/bin/env python3
#------------------------------------------------------------------------------
# emParticleFoam tutorial mrFluid: chain statistics and wall stress of a case.
# Copyright (C) 2026 emParticleFoam authors. GPL-3.0-or-later.
#
#   chains.py CASE B3 [CASE B3 ...]
#
# Per case, from postProcessing/emCloud/0/trajectories.dat (t id x y z U),
# postProcessing/topWall/0/force.dat (OpenFOAM's forces function object:
# the fluid's force on the moving wall) and
# postProcessing/emCloud/0/wallForces.csv (the cloud's wallForces: the
# particles' contact force on it), writes CASE/chains.csv, one row per
# trajectory time:
#   t, chainFraction, meanChainLength, order, bonds
# and prints one row of stress.csv for the case:
#   B3, tau, tauFluid, tauParticles, chainFraction, meanChainLength, order
# where
#   bond         two particles closer than 1.02 (R_i + R_j), in contact
#                or nearly (minimum image
#                across the periodic x1, x2)
#   chain        a cluster of 3 or more bonded particles; chainFraction the
#                fraction of the particles in chains, meanChainLength their
#                mean number of particles
#   order        <P2(cos theta)> = <(3 cos^2 theta - 1)/2> over the bonds,
#                theta the angle of the bond to the field (x3): 1 along
#                it, 0 isotropic, -1/2 across it (0 when there is no bond)
#   tau          shear stress on the moving wall [Pa], tauFluid +
#                tauParticles, each -F1/A of a force on the wall along x1
#                averaged over the last 40 % of the run: tauFluid the
#                fluid's traction (forces: pressure + viscous; on a flat
#                wall the pressure has no x1 part), tauParticles the
#                particles' contact force (wallForces, sampled every
#                step; zero with frictionless walls, whose contact force
#                is normal to the wall)
# The statistics of the last time are those of stress.csv.
#------------------------------------------------------------------------------
import math
import os
import sys

L = 1.0         # period in x1 and x2 [m]
AREA = 1.0      # area of the moving wall [m^2]
R = 0.05        # particle radius [m] (system/emPlaceParticlesDict)
BOND = 1.02     # bond distance / (R_i + R_j): in contact
TAIL = 0.4      # the stress is averaged over this last fraction of the run


def trajectories(case):
    rows = {}
    with open(os.path.join(case, 'postProcessing/emCloud/0/trajectories.dat')) as f:
        for line in f:
            if line.startswith('#') or not line.strip():
                continue
            v = [float(x) for x in line.split()]
            rows.setdefault(v[0], []).append((v[2], v[3], v[4]))
    return rows


def statistics(x):
    n = len(x)
    parent = list(range(n))

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    order, bonds = 0.0, 0
    for i in range(n):
        for j in range(i + 1, n):
            d = [x[j][c] - x[i][c] for c in range(3)]
            for c in range(2):
                d[c] -= L*round(d[c]/L)
            r = math.sqrt(sum(e*e for e in d))
            if r < BOND*2*R:
                bonds += 1
                cos = d[2]/r
                order += 1.5*cos*cos - 0.5
                parent[find(i)] = find(j)
    size = {}
    for i in range(n):
        size[find(i)] = size.get(find(i), 0) + 1
    chains = [s for s in size.values() if s >= 3]
    fraction = sum(chains)/n if n else 0
    length = sum(chains)/len(chains) if chains else 0
    return fraction, length, order/bonds if bonds else 0, bonds


def tailMean(path, column):
    """Mean of a column of a postProcessing file ('(', ')' and ',' as
    blanks; comment and header lines skipped) over the last TAIL of its
    times"""
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith('#') or not line.strip() or line[0].isalpha():
                continue
            v = [float(x) for x in line.replace('(', ' ').replace(')', ' ')
                 .replace(',', ' ').split()]
            rows.append((v[0], v[column]))
    tEnd = rows[-1][0]
    tail = [x for t, x in rows if t >= (1 - TAIL)*tEnd]
    return sum(tail)/len(tail)


def wallStress(case):
    """(tauFluid, tauParticles): -F1/A of the fluid's total force on the
    top wall (force.dat: t, total, pressure, viscous) and of the
    particles' (wallForces.csv: t, then Fx Fy Fz contacts per contact
    patch, bottom and top in the order of patchInteraction's patches)"""
    fluid = tailMean(os.path.join(case, 'postProcessing/topWall/0/force.dat'), 1)
    path = os.path.join(case, 'postProcessing/emCloud/0/wallForces.csv')
    header = open(path).readline().strip().split(',')
    particles = tailMean(path, header.index('Fx_top'))
    # + 0.0: a zero force is written 0, not -0
    return -fluid/AREA + 0.0, -particles/AREA + 0.0


def main(args):
    for case, B in zip(args[0::2], args[1::2]):
        rows = trajectories(case)
        with open(os.path.join(case, 'chains.csv'), 'w') as out:
            out.write('t,chainFraction,meanChainLength,order,bonds\n')
            for t in sorted(rows):
                s = statistics(rows[t])
                out.write('%g,%.4f,%.3f,%.4f,%d\n' % ((t,) + s))
        last = statistics(rows[max(rows)])
        fluid, particles = wallStress(case)
        print('%s,%.6g,%.6g,%.6g,%.4f,%.3f,%.4f'
              % (B, fluid + particles, fluid, particles, last[0], last[1],
                 last[2]))


if __name__ == '__main__':
    if len(sys.argv) < 3 or len(sys.argv) % 2 != 1:
        sys.exit(__doc__ or 'usage: chains.py CASE B3 [CASE B3 ...]')
    main(sys.argv[1:])
