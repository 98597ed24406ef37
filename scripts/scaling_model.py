#!/usr/bin/env python3
"""The time-per-macro-step model of docs/scaling.md: tpd's decomposed mechanics and shared heat solve at
N grains on R ranks, from the per-grain costs measured here (scripts/bench-mechanics-ranks,
scripts/bench-heat-ranks) and stated cluster figures. Prints the two tables docs/scaling.md quotes: a macro-step
with the dynamic response (DEM steps), and one with a quasi-static relaxation (FIRE substeps; the stage's one
decomposition, the grains' motion and radii gathered onto every rank after each relaxation; beside it what
cutting the bed from the whole and gathering it back at every macro-step cost before).
Usage: scripts/scaling_model.py [--dem-ns 73] [--heat-ns 460] [--fire-ns 125] [--whole-ns 4400] [--motion-ns 600]
                                [--latency-us 2] [--bandwidth-gbs 2]"""
import argparse
import math

p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
p.add_argument("--dem-ns", type=float, default=73.0, help="[ns] per grain per DEM step, one core (measured: 1e5 bed, 1 rank)")
p.add_argument("--heat-ns", type=float, default=460.0, help="[ns] per grain per CVODE step incl. AMG setups (1e5 bed, rtol 1e-6)")
p.add_argument("--latency-us", type=float, default=2.0, help="[us] per message (a typical InfiniBand cluster)")
p.add_argument("--bandwidth-gbs", type=float, default=2.0, help="[GB/s] per rank, off the node")
p.add_argument("--dem-steps", type=int, default=1000, help="DEM steps (force evaluations) per macro-step")
p.add_argument("--cvode-steps", type=int, default=5, help="CVODE steps per macro-step")
p.add_argument("--walls", type=int, default=5)
p.add_argument("--fire-ns", type=float, default=125.0, help="[ns] per grain per FIRE substep, one core (1e5 bed, serial relaxation)")
p.add_argument("--relax-substeps", type=int, default=3000, help="FIRE substeps per relaxation (the 3D cycling runs: 2700-5800)")
p.add_argument("--whole-ns", type=float, default=4400.0, help="[ns] per grain of the whole bed and rank, per relaxation: "
               "cutting it and gathering it back (1e5 bed, 2 ranks)")
p.add_argument("--motion-ns", type=float, default=600.0, help="[ns] per grain of the whole bed and rank, per macro-step: "
               "gathering the grains' motion and radii (1e5 bed, 2 ranks: 0.06 s)")
a = p.parse_args()
alpha, beta = a.latency_us * 1e-6, a.bandwidth_gbs * 1e9
rho = 1.41  # [1/d^3] grain centres per d^3 at packing fraction 0.74 (the hcp bench bed)
# [d] the ghost layer's effective thickness: 2 r + skin is 1.1 d, but the bench's one cut (a 47 d x 32 d face)
# gave 3164 ghosts per rank where 1.1 d of hcp would hold 2330: calibrated to the measurement.
reach = 1.5


def ghosts(n):
    # A cube of n grains: six faces of thickness `reach` (edges and corners: the cube of side L + 2 reach).
    side = (n / rho) ** (1.0 / 3.0)
    return rho * ((side + 2 * reach) ** 3 - side ** 3)


def dem_step(n, ranks):
    g = ghosts(n)
    compute = a.dem_ns * 1e-9 * (n + 0.5 * g)  # the pairs across a cut are evaluated on both sides
    halo = 26 * alpha + 80.0 * g / beta  # 80 B per ghost (x, v, w, r) to up to 26 neighbours
    reductions = 2 * alpha * math.log2(ranks) + alpha * math.log2(ranks) + ranks * 24.0 * a.walls / beta
    return compute, halo, reductions


def cvode_step(n, ranks):
    compute = a.heat_ns * 1e-9 * n
    iterations = 5.0  # PCG iterations per CVODE step (1225 / 244 measured), each with a halo and 2 dot products
    halo = (iterations + 1.5) * (26 * alpha + 8.0 * ghosts(n) / beta)
    reductions = (2 * iterations + 3) * 2 * alpha * math.log2(ranks)
    amg_coarse = 54.0 / 244.0 * 20 * alpha * math.log2(ranks) ** 2  # AMG setup's coarse levels: latency-bound
    return compute, halo, reductions + amg_coarse


print(f"| N | ranks | grains/rank | ghosts/rank | DEM step [ms] (compute / halo / reductions) | CVODE step [ms] | macro-step [s] "
      f"({a.dem_steps} DEM + {a.cvode_steps} CVODE steps) | parallel efficiency |")
print("|---|---|---|---|---|---|---|---|")
for N in (1e7, 1e8):
    for R in (64, 256, 1024):
        n = N / R
        dc, dh, dr = dem_step(n, R)
        hc, hh, hr = cvode_step(n, R)
        macro = a.dem_steps * (dc + dh + dr) + a.cvode_steps * (hc + hh + hr)
        ideal = a.dem_steps * a.dem_ns * 1e-9 * N / R + a.cvode_steps * a.heat_ns * 1e-9 * N / R
        print(f"| {N:.0e} | {R} | {n:.3g} | {ghosts(n):.3g} | {1e3*(dc+dh+dr):.3g} ({1e3*dc:.3g} / {1e3*dh:.2g} / {1e3*dr:.2g}) | "
              f"{1e3*(hc+hh+hr):.3g} | {macro:.3g} | {ideal/macro:.2f} |")


def fire_substep(n, ranks):
    compute, halo, reductions = dem_step(n, ranks)
    compute *= a.fire_ns / a.dem_ns
    # FIRE's power and mixing norms: two more all-gathers of 1 and 4 doubles; the test every 20 substeps: 3 more.
    reductions += (2 + 3 / 20) * alpha * math.log2(ranks) + ranks * 8.0 * (5 + 3 * 4 * a.walls / 20) / beta
    return compute, halo, reductions


def whole_bed(N, ranks):
    # Cutting the relaxation's bed from the whole one and gathering it back: O(N) on every rank (the whole
    # bed's lists rebuilt, every grain's state and springs, about 130 B, into every rank).
    return a.whole_ns * 1e-9 * N + 130.0 * N / beta


def motion_back(N, ranks):
    # The stage's one decomposition: after each relaxation the grains' motion and radii (88 B a grain) into
    # every rank, and the whole's lists checked; O(N) on every rank still.
    return a.motion_ns * 1e-9 * N + 88.0 * N / beta


print()
print(f"| N | ranks | FIRE substep [ms] (compute / halo / reductions) | motion gather [s] | CVODE step [ms] | macro-step [s] "
      f"({a.relax_substeps} substeps + {a.cvode_steps} CVODE steps) | parallel efficiency | with a cut + gather per macro-step (before) "
      f"| without any gather |")
print("|---|---|---|---|---|---|---|---|---|")
for N in (1e7, 1e8):
    for R in (64, 256, 1024):
        n = N / R
        fc, fh, fr = fire_substep(n, R)
        hc, hh, hr = cvode_step(n, R)
        whole, motion = whole_bed(N, R), motion_back(N, R)
        local = a.relax_substeps * (fc + fh + fr) + a.cvode_steps * (hc + hh + hr)
        ideal = a.relax_substeps * a.fire_ns * 1e-9 * N / R + a.cvode_steps * a.heat_ns * 1e-9 * N / R
        print(f"| {N:.0e} | {R} | {1e3*(fc+fh+fr):.3g} ({1e3*fc:.3g} / {1e3*fh:.2g} / {1e3*fr:.2g}) | {motion:.3g} | "
              f"{1e3*(hc+hh+hr):.3g} | {local + motion:.3g} | {ideal/(local + motion):.2f} | {ideal/(local + whole):.2f} | "
              f"{ideal/local:.2f} |")
