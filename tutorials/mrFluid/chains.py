#!/usr/bin/env python3
#------------------------------------------------------------------------------
# emParticleFoam tutorial mrFluid: chain statistics and wall stress of a case.
# Copyright (C) 2026 emParticleFoam authors. GPL-3.0-or-later.
#
#   chains.py CASE B3 [CASE B3 ...]
#
# Per case, from postProcessing/emCloud/0/trajectories.dat (t id x y z U)
# and postProcessing/topLayer/0/U (the fluid velocity in the cells next to
# the moving wall), writes CASE/chains.csv, one row per trajectory time:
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
#   tau          shear stress on the moving wall [Pa]: -F1/A of the fluid's
#                traction, mu (U_wall - <u1>)/(dz/2) over the top cell
#                layer (a flat wall: the pressure has no x1 part), averaged
#                over the last 40 % of the run; tauParticles the particles' contact
#                force on the wall along x1: zero, the wall contact has no
#                friction (its force is normal to the wall)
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
MU = 1.0        # fluid viscosity nu rho [Pa s] (constant/transportProperties)
UWALL = 0.02    # speed of the moving wall [m/s] (0/U)
DZ = 1.0/8      # cell height [m] (system/blockMeshDict)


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


def wallStress(case):
    """-F1/A of the fluid on the wall, mu (U_wall - <u1>)/(dz/2), averaged
    over the last TAIL of the run"""
    rows = []
    with open(os.path.join(case, 'postProcessing/topLayer/0/U')) as f:
        for line in f:
            if line.startswith('#') or not line.strip():
                continue
            v = [float(x) for x in line.replace('(', ' ').replace(')', ' ').split()]
            u1 = v[1::3]
            rows.append((v[0], MU*(UWALL - sum(u1)/len(u1))/(0.5*DZ)))
    tEnd = rows[-1][0]
    tail = [tau for t, tau in rows if t >= (1 - TAIL)*tEnd]
    return sum(tail)/len(tail)


def main(args):
    for case, B in zip(args[0::2], args[1::2]):
        rows = trajectories(case)
        with open(os.path.join(case, 'chains.csv'), 'w') as out:
            out.write('t,chainFraction,meanChainLength,order,bonds\n')
            for t in sorted(rows):
                s = statistics(rows[t])
                out.write('%g,%.4f,%.3f,%.4f,%d\n' % ((t,) + s))
        last = statistics(rows[max(rows)])
        tau = wallStress(case)
        print('%s,%.6g,%.6g,0,%.4f,%.3f,%.4f'
              % (B, tau, tau, last[0], last[1], last[2]))


if __name__ == '__main__':
    if len(sys.argv) < 3 or len(sys.argv) % 2 != 1:
        sys.exit(__doc__ or 'usage: chains.py CASE B3 [CASE B3 ...]')
    main(sys.argv[1:])
