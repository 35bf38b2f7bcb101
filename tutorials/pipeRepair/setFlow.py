#!/usr/bin/env python3
# emParticleFoam tutorial pipeRepair: write 0/U, the developed laminar
# (Hagen-Poiseuille) flow u_x = 2 Um (1 - r^2/a^2) of the pipe, radius a,
# at the cell centres and on the inlet and outlet faces (0 on the walls),
# from 0/C (postProcess -func writeCellCentres).
# Copyright (C) 2026 emParticleFoam authors. GPL-3.0-or-later.
#
#   ./setFlow.py Um a       e.g. ./setFlow.py 0.01 0.005
import re
import sys

Um, a = float(sys.argv[1]), float(sys.argv[2])


def vectors(text):
    return [tuple(float(c) for c in v.split())
            for v in re.findall(r"\(([^()]+)\)", text)]


def section(text, name):
    """The nonuniform list of a patch (or the internal field) of 0/C"""
    if name == "internalField":
        at = text.index("internalField")
    else:
        at = text.index(name, text.index("boundaryField"))
    start = text.index("(", text.index("List<vector>", at))
    depth, i = 0, start
    while True:
        depth += {"(": 1, ")": -1}.get(text[i], 0)
        if depth == 0:
            return text[start + 1:i]
        i += 1


def profile(points):
    rows = []
    for x, y, z in points:
        u = max(0.0, 2*Um*(1 - (y*y + z*z)/(a*a)))
        rows.append("(%.12g 0 0)" % u)
    return "List<vector>\n%d\n(\n%s\n)" % (len(rows), "\n".join(rows))


C = open("0/C").read()
with open("0/U", "w") as f:
    f.write("FoamFile { version 2.0; format ascii; class volVectorField;"
            " location \"0\"; object U; }\n")
    f.write("// Written by setFlow.py: Hagen-Poiseuille, Um = %g m/s,"
            " a = %g m\n" % (Um, a))
    f.write("dimensions [0 1 -1 0 0 0 0];\n")
    f.write("internalField nonuniform %s;\n"
            % profile(vectors(section(C, "internalField"))))
    f.write("boundaryField\n{\n")
    for patch in ("inlet", "outlet"):
        f.write("    %s { type fixedValue; value nonuniform %s; }\n"
                % (patch, profile(vectors(section(C, patch)))))
    f.write("    wall { type noSlip; }\n    damaged { type noSlip; }\n}\n")
