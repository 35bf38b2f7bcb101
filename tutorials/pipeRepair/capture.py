#!/usr/bin/env python3
# emParticleFoam tutorial pipeRepair: the capture fraction of each case of
# the sweep, from what the runs wrote: particles introduced (the cloud's
# injection state), deposited per wall patch (the sum of depositedNumber
# on the patch), in flight (the cloud's marker) and escaped (the log's last
# cloud line), at the last time of each case field_<moment>/.
# Copyright (C) 2026 emParticleFoam authors. GPL-3.0-or-later.
#
#   ./capture.py > capture.csv
import glob
import math
import os
import re

MU0_4PI = 1e-7
GAP = 0.003         # magnet centre to the damaged wall [m]


def last_time(case):
    times = [d for d in os.listdir(case)
             if re.fullmatch(r"[0-9.e+-]+", d) and float(d) > 0]
    return max(times, key=float)


def entry(text, key):
    return float(re.search(r"\b%s\s+([^;]+);" % key, text).group(1))


def patch_sum(path, patch):
    text = open(path).read()
    at = text.index(patch, text.index("boundaryField"))
    block = text[at:text.index("}", at)]
    m = re.search(r"value\s+uniform\s+([0-9.eE+-]+)", block)
    if m:
        return None  # uniform: needs the face count (not met: calculated)
    m = re.search(r"List<scalar>\s*\d+\s*\(([^)]*)\)", block)
    if m:
        return sum(float(v) for v in m.group(1).split())
    m = re.search(r"List<scalar>\s*(\d+)\s*\{([^}]*)\}", block)
    return int(m.group(1))*float(m.group(2))


def case_row(case):
    moment = float(case.split("_", 1)[1])
    t = last_time(case)
    state = open(os.path.join(case, t, "uniform/lagrangian/emCloud/"
                              "injection")).read()
    introduced = int(entry(state, "nIntroduced"))
    refused = int(entry(state, "nRefused"))
    marker = open(os.path.join(case, t, "uniform/lagrangian/emCloud/"
                               "cloudState")).read()
    flight = int(entry(marker, "nParticles"))
    dep = os.path.join(case, t, "depositedNumber")
    damaged = patch_sum(dep, "damaged") or 0.0
    wall = patch_sum(dep, "wall") or 0.0
    log = open(os.path.join(case, "log.emParticleFoam")).read()
    escaped = int(re.findall(r"Cloud emCloud: \d+ particles, (\d+) escaped",
                             log)[-1])
    B = MU0_4PI*2*moment/GAP**3
    return {
        "moment_Am2": moment, "B_wall_T": B, "time_s": float(t),
        "introduced": introduced, "refused": refused, "in_flight": flight,
        "deposited_wall": int(round(wall)),
        "deposited_damaged": int(round(damaged)), "escaped": escaped,
        "capture_fraction": damaged/introduced if introduced else math.nan,
        "wall_fraction": wall/introduced if introduced else math.nan,
    }


rows = sorted((case_row(c) for c in glob.glob("field_*")),
              key=lambda r: r["moment_Am2"])
keys = list(rows[0].keys())
print(",".join(keys))
for r in rows:
    print(",".join("%.6g" % r[k] if isinstance(r[k], float) else str(r[k])
                   for k in keys))
