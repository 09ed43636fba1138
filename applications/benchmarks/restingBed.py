#!/usr/bin/python3
"""Resting-bed benchmark (not a test): a bed of 24 x 24 columns of 6 glass
spheres of 1 mm (3456) at rest on the floor of a box of hard walls
(24 x 24 x 12 mm, e = 0.9, mu = 0.3, gravity, dt = 1e-4 s), run for
--steps steps serially, on 2 ranks (two slabs side by side: the bed cut
in two) and on 4 (2 x 2 columns), with `collisionModel trajectory`
(parallel halo). Every step has about 10 000 resting contacts, and the
networks span the ranks: their sweeps are solved by the ranks together
(restingExchange.H), none gathered.

    source etc/bashrc && /usr/bin/python3 applications/benchmarks/restingBed.py
        [--steps 30] [--repeat 3] [--ranks 1 2 4] [--work DIR]

Figures, from the end of the first step (cold: no impulses carried yet) to
the end of the last:
  model cpu    the mean CPU time of the model's own work per step of the
               busiest rank (collisions.dat cpuMeanMax; decomposed, less the
               time in the model's exchanges), and against the serial one
  exchanges    the most CPU time one rank spent in the model's exchanges
               per step (waiting for the others included)
  replicated   steps the halo check rejected (resolved replicated)
  bodies held  own parcels on the fullest rank plus the copies of the rank
               with the most: the model's memory per rank is in proportion
  sweeps       the median number of sweeps of the resting solution
Each case runs --repeat times and the fastest counts. 4 ranks on the 2
cores of the test machine are oversubscribed; MPI yields while idle so
that CPU times count work.

Projection to 1024 ranks (weak scaling, 1728 spheres a rank in cubic
blocks): a rank's model work is that of its own parcels and of its copies
(a layer of one diameter around its block, as the 2-rank run
measures: 144 copies for a cut of 24 x 6 spheres), its exchanges two per sweep,
each a latency of about 10 us on a cluster's network plus the copies'
bytes. Printed with the assumptions.
"""

import argparse
import os
import statistics
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "scripts"))
from trajectoryCase import BoxCase, Parcel  # noqa: E402
from collisionsDat import read_collisions  # noqa: E402

D, RHO, DT = 1e-3, 2500.0, 1e-4
N, LAYERS = 24, 6
SIZE = (N * D, N * D, 2 * LAYERS * D)
LAW = {"e": 0.9, "mu": 0.3}


def bed():
    r = D / 2
    return [Parcel(((i + 0.5) * D, (j + 0.5) * D, r + k * D), (0, 0, 0), d=D, rho=RHO)
            for i in range(N) for j in range(N) for k in range(LAYERS)]


def run(work, nProcs, steps, tag):
    os.environ["OMPI_MCA_mpi_yield_when_idle"] = "1"
    case = BoxCase(os.path.join(work, "bed_%d_%s" % (nProcs, tag)), size=SIZE, cells=(12, 12, 6),
                   deltaT=DT, endTime=steps * DT, writeInterval=steps,
                   g=(0, 0, -9.81), forces=["gravity"],
                   coeffs=dict(LAW, walls={"walls": dict(LAW)}))
    case.run(bed(), nProcs=nProcs, method="columns")
    rows = read_collisions(case)[1:]
    last = rows[-1]
    cpu = last["cpuMeanMax"] if nProcs > 1 else statistics.mean(r["cpu"] for r in rows)
    return dict(cpu=cpu,
                exchange=statistics.mean(r.get("exchangeMax", 0) for r in rows),
                replicated=int(sum(r.get("replicated", 0) for r in rows)),
                held=max(r.get("ownMax", len(bed())) + r.get("copiesMax", 0) for r in rows),
                copies=max(r.get("copiesMax", 0) for r in rows),
                own=max(r.get("ownMax", len(bed())) for r in rows),
                sweeps=statistics.median(r["sweeps"] for r in rows),
                resting=statistics.median(r["resting"] for r in rows),
                across=statistics.median(r.get("restingAcross", 0) for r in rows))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--steps", type=int, default=30)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--ranks", type=int, nargs="+", default=[1, 2, 4])
    ap.add_argument("--work", default=None)
    args = ap.parse_args()
    work = args.work or tempfile.mkdtemp(prefix="restingBed")
    best = {}
    for k in range(args.repeat):
        for n in (args.ranks if k % 2 == 0 else args.ranks[::-1]):
            r = run(work, n, args.steps, str(k))
            if n not in best or r["cpu"] < best[n]["cpu"]:
                best[n] = r
    serial = best.get(1)
    print("Resting bed: %d spheres of 1 mm in %d x %d columns of %d, %d steps of %g s, "
          "fastest of %d runs\n" % (len(bed()), N, N, LAYERS, args.steps, DT, args.repeat))
    print("| ranks | model cpu per step, busiest rank [ms] | against serial | exchanges [ms] "
          "| replicated steps | bodies held (own + copies) | resting contacts | sweeps (median) |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|")
    for n in sorted(best):
        r = best[n]
        print("| %d | %.2f | %s | %.2f | %d | %d (%d + %d) | %d | %g |"
              % (n, 1e3 * r["cpu"], "%.2fx" % (r["cpu"] / serial["cpu"]) if serial else "-",
                 1e3 * r["exchange"], r["replicated"], r["held"], r["own"], r["copies"],
                 r["resting"], r["sweeps"]))
    if serial:
        per = serial["cpu"] / len(bed())
        own = 1728
        side = own ** (1 / 3)
        copies = (side + 2) ** 3 - own        # a layer of 1 d around the block
        sweeps = max(r["sweeps"] for r in best.values())
        latency = 10e-6
        work_ = per * (own + copies)
        comm = 2 * (sweeps + 1) * latency
        print("\nProjection to 1024 ranks, 1728 spheres a rank (1.8 million), cubic blocks: "
              "copies %d a rank (a layer of 1 d, as measured here), model work %.2f ms a step (the serial cost a "
              "sphere, %.3g us, times own and copies), exchanges %d x 10 us = %.2f ms "
              "(two a sweep, %g sweeps); against one rank's share of the serial run, %.2f ms: %.2fx"
              % (copies, 1e3 * work_, 1e6 * per, 2 * (sweeps + 1), 1e3 * comm, sweeps,
                 1e3 * per * own, (work_ + comm) / (per * own)))


if __name__ == "__main__":
    main()
