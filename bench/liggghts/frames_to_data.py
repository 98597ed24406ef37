#!/usr/bin/env python3
"""Writes the last frame of a tpd frames.h5 as a LIGGGHTS data file (atom_style granular:
id type diameter density x y z), so that LIGGGHTS starts from the very bed tpd starts from.
Usage: frames_to_data.py FRAMES.h5 DENSITY[kg/m^3] BOX_XY[m] OUT.data"""
import sys

import h5py

frames, density, box_xy, out = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), sys.argv[4]
with h5py.File(frames, "r") as f:
    x = f["position"][-1]  # [m] (n, 3)
    r = f["radius"][-1]    # [m] (n,)
top = float((x[:, 2] + r).max())  # [m] the highest grain surface
with open(out, "w") as o:
    o.write(f"LIGGGHTS data file: last frame of {frames}\n\n{len(r)} atoms\n1 atom types\n\n")
    o.write(f"0.0 {box_xy:.9g} xlo xhi\n0.0 {box_xy:.9g} ylo yhi\n0.0 {2.0 * top:.9g} zlo zhi\n\nAtoms\n\n")
    for i, (p, ri) in enumerate(zip(x, r), start=1):
        o.write(f"{i} 1 {2.0 * ri:.17g} {density:.9g} {p[0]:.17g} {p[1]:.17g} {p[2]:.17g}\n")
print(f"{out}: {len(r)} grains, bed top at {top:.6g} m")
