#!/usr/bin/python3
"""Parallel benchmark (not a test): the dilute scene of dilute.py (2 %
solids, d = 1 mm, rms speed 1 m/s) with N parcels (default 1e5) on 1, 2
and 4 ranks, collisionModel none and trajectory (parallel halo, and
optionally parallel replicated), at the scene's step (dt = 1e-4 s, 0.1 d
per step at the rms speed) and at ten times it (about one diameter per
step, where the model is worth most).

    source etc/bashrc && /usr/bin/python3 applications/benchmarks/parallel.py
        [--size 1e5] [--steps 20] [--repeat 3] [--ranks 1 2 4]
        [--factors 1 10] [--replicated] [--work DIR]

Decomposition: 'simple' slabs along x on 2 ranks, 'hierarchical' 2 x 2
pillars on 4 (the compact blocks scotch would give for a cube; Debian's
v1912 has no scotch). 4 ranks on the 2 cores of the test machine are
oversubscribed; MPI yields while idle (OMPI_MCA_mpi_yield_when_idle 1) so
that the CPU times below count work, not waiting.

Figures, per step (from the end of the first step to the end of the last):
  model cpu    the CPU time of the model's own work per step on each rank
               (decomposed, less the time in the model's exchanges), the
               rank's mean over the steps (collisions.dat cpuMeanMin,
               cpuMeanMax: of the least and the most busy rank), and the
               busiest rank's against the serial figure
  slowest      the mean over the steps of the most one rank spent in a
               step (collisions.dat cpuMax; which rank that is changes
               from step to step), and against the serial figure
  exchanges    the most CPU time one rank spent in the model's exchanges
               (collisions.dat exchangeMax): there it waits for the others
               (MPI polls), so it is mostly the imbalance of the ranks' work
  solver       the master's ExecutionTime per step (CPU), with the model
               and with `none` on the same ranks in the same run, and their
               ratio
  parcels      own parcels on the fullest rank, copies on the rank with the
               most, and their ratio (copies / own)
  bytes        most bytes one rank sent in a step (positions, copies and
               their histories)
  replicated   steps the halo check rejected (resolved replicated)
  same core    on 2 ranks, each rank against the serial run on its core:
               the two ranks are bound to the cores (rank r to core r)
               and the serial case runs once on each core (taskset) in
               every round; the larger of the two ratios. The cores of a
               virtual machine need not be alike: on the test machine one
               ran the serial model up to a third slower than the other,
               and which one changed within the hour. Only 2-rank runs are
               bound: 4 ranks on 2 cores are left to the scheduler.
  twin         the serial case run twice at once, side by side (two
               processes, as two ranks run on the two cores): what the
               machine's shared memory and caches cost a rank, whatever
               the model does; the busiest rank on 2 ranks against it
Each case runs --repeat times and the fastest run counts (single runs
scatter by +-30 % on a shared virtual machine); the runs go in rounds,
every case once a round (every other round in the reverse order), so
that a drift of the machine's speed during the script reaches all rows
alike. The machine's speed also drifts within minutes (by 30 % within an
hour on the test machine), so the fastest runs of two cases can come
from different rounds: a second table gives the ratios of each round's
own runs (busiest / serial, x none), their median and range.

Then a projection to 16 .. 1024 ranks of a 1e6-parcel scene of the same
kind (not run; needs the 4-rank rows): see project().
"""

import argparse
import math
import os
import statistics
import sys
import tempfile
import threading

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "scripts"))
import dilute  # noqa: E402
import trajectoryCase as tc  # noqa: E402
from collisionsDat import read_collisions  # noqa: E402

MODELS = {
    "none": ("none", {}),
    "trajectory": ("trajectory", dilute.TRAJ),
    "traj-replicated": ("trajectory", dict(dilute.TRAJ, parallel="replicated")),
}


def method(nProcs):
    return "simple" if nProcs <= 2 else "hierarchical"


def mean(values):
    return sum(values)/len(values) if values else float("nan")


def prepare(model, n, steps, parcels, L, nProcs, factor, work, tag="", core=None):
    name, coeffs = MODELS[model]
    cells = max(1, int(round(L/dilute.CELL)))
    dt = dilute.DT*factor
    case = tc.BoxCase(
        os.path.join(work, "N%d_%s_np%d_x%g%s" % (n, model, nProcs, factor, tag)),
        size=(L, L, L),
        cells=(cells, cells, cells), deltaT=dt, endTime=steps*dt,
        writeInterval=10*steps + 1000, collisionModel=name, coeffs=coeffs,
        patchInteraction=dilute.REBOUND)
    if core is not None:
        case.launcher = ["taskset", "-c", str(core)]
    case.write(parcels)
    case.prepare()
    case.model = name
    case.nProcs = nProcs
    return case


#: Open MPI's binding of rank r to core r (2-rank runs)
BOUND = {"OMPI_MCA_rmaps_base_mapping_policy": "core",
         "OMPI_MCA_hwloc_base_binding_policy": "core"}


def measure(case):
    """One run of a prepared case: its figures per step."""
    if case.nProcs > 1:
        bound = case.nProcs == 2 and (os.cpu_count() or 1) >= 2
        saved = {k: os.environ.get(k) for k in BOUND}
        if bound:
            os.environ.update(BOUND)
        try:
            case.solveParallel(case.nProcs, method(case.nProcs), reconstruct=False)
        finally:
            for k, v in saved.items():
                if v is None:
                    os.environ.pop(k, None)
                else:
                    os.environ[k] = v
    else:
        case.solve()
    ex = [float(x) for x in dilute.EXEC.findall(case.log)]
    row = {"solver": (ex[-1] - ex[0])/(len(ex) - 1)}
    if case.model == "trajectory":
        rows = read_collisions(case)[1:]
        col = lambda c: [r[c] for r in rows]  # noqa: E731
        row.update(cpuMax=mean(col("cpuMax")),
                   meanMin=rows[-1]["cpuMeanMin"], meanMax=rows[-1]["cpuMeanMax"],
                   exchangeMax=mean(col("exchangeMax")),
                   copiesMax=mean(col("copiesMax")), ownMax=mean(col("ownMax")),
                   bytesMax=mean(col("bytesMax")), replicated=sum(col("replicated")),
                   steps=len(rows))
        if case.nProcs == 2:
            # rank 0's figure is the master's (cpu), rank 1's the other one
            row["rankMeans"] = [mean(col("cpu")),
                                mean([r["cpuMin"] + r["cpuMax"] - r["cpu"] for r in rows])]
    return row


def measureTwins(twins):
    """One run of each of the twin serial cases, at the same time: their
    figures averaged."""
    rows = [None]*len(twins)

    def run(k):
        rows[k] = measure(twins[k])
    threads = [threading.Thread(target=run, args=(k,)) for k in range(len(twins))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    if any(r is None for r in rows):
        raise RuntimeError("a twin serial run failed (see its log)")
    return {key: mean([r[key] for r in rows]) for key in ("solver", "meanMax")}


def effectiveWidth(copiesPerOwn, L):
    """The width W of the shell of copies that a copies / own fraction
    measured on 4 ranks (2 x 2 pillars of the box L: L x L/2 x L/2, two
    faces and an edge towards the neighbours) gives: copies / own =
    4 W/L + 4 (W/L)^2."""
    return L*(-1 + math.sqrt(1 + copiesPerOwn))/2


#: Rounds of messages of a decomposed (halo) step of the model: reductions
#: (the meet before its clock starts, the resting speed, the halo width, the
#: processors' boxes (gather and scatter), the wall faces' region, the
#: faces' reach, the verdict with the step's counts, the log's times) and
#: point-to-point exchanges (the positions near each neighbour, the copies,
#: their histories, the sped-up parcels, the wall impacts), each with
#: PstreamBuffers' all-to-all of the sizes
REDUCTIONS, EXCHANGES = 9, 5

#: Latency of one message [s], bandwidth [bytes/s], neighbours of a cube
LATENCY, BANDWIDTH, NEIGHBOURS = 5e-6, 1e9, 26


def project(cost, W, N=1e6):
    """The model's CPU per step on P ranks for N parcels: own N/P plus the
    copies, each costing the serial per-parcel cost (measured), plus the
    exchange: each rank sends its boundary parcels' positions, copies and
    histories (about 200 bytes a copy, at BANDWIDTH) to its NEIGHBOURS in
    each of the EXCHANGES, at LATENCY a message, and each exchange's
    all-to-all of sizes and each of the REDUCTIONS (a tree: gather and
    scatter) takes log2(P) and 2 log2(P) latencies. Copies: the parcels
    within W of a cubic subdomain of side l = L/P^(1/3) (L the box of N
    parcels at 2 % solids): ((l + 2W)^3 - l^3)/l^3 of own (scotch blocks
    are about cubes), with W the width the copies measured on 4 ranks
    give (effectiveWidth): the pairs' reaches do not depend on the
    decomposition. (The halo width H, the largest sum of two reaches, is
    the bound W <= H.)"""
    L = (N*math.pi/6*dilute.D**3/dilute.PHI)**(1/3)
    rows = []
    for P in (16, 64, 256, 1024):
        l = L/P**(1/3)
        f = ((l + 2*W)**3 - l**3)/l**3
        own = N/P
        compute = cost*own*(1 + f)
        hops = math.log2(P)
        comm = (200*own*f/BANDWIDTH + EXCHANGES*(NEIGHBOURS + hops)*LATENCY
                + REDUCTIONS*2*hops*LATENCY)
        rows.append((P, own, f, 1e3*compute, 1e3*comm, 1e3*(compute + comm)))
    return L, rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--size", type=float, default=1e5)
    ap.add_argument("--steps", type=int, default=20)
    ap.add_argument("--repeat", type=int, default=3,
                    help="runs of each case; the fastest counts (default 3)")
    ap.add_argument("--ranks", type=int, nargs="+", default=[1, 2, 4])
    ap.add_argument("--factors", type=float, nargs="+", default=[1, 10],
                    help="time steps, in units of the scene's 1e-4 s")
    ap.add_argument("--replicated", action="store_true",
                    help="also run parallel replicated (every rank every parcel)")
    ap.add_argument("--work", default=os.path.join(tempfile.gettempdir(), "trajectoryParallelBench"))
    args = ap.parse_args()
    os.environ["OMPI_MCA_mpi_yield_when_idle"] = "1"
    n = int(args.size)
    parcels, L = dilute.scene(n)
    models = ["none", "trajectory"] + (["traj-replicated"] if args.replicated else [])
    vmax = max(math.sqrt(sum(u*u for u in p.U)) for p in parcels)

    print("| step | ranks | model | model cpu per rank [ms/step] (min - max) | busiest / serial "
          "| slowest of each step [ms/step] | max / serial "
          "| exchanges (most) [ms/step] | solver [ms/step] | none [ms/step] | x none | own (fullest rank) | copies (most) "
          "| copies / own | bytes sent (most) | replicated steps |")
    print("|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    # Every case prepared first, then run in rounds (each round runs every
    # case once): a drift of the machine's speed over the script's minutes
    # then reaches every row alike. The fastest run of each case counts.
    cases = {}
    for factor in args.factors:
        for ranks in args.ranks:
            for model in models:
                cases[(factor, ranks, model)] = prepare(model, n, args.steps, parcels, L,
                                                        ranks, factor, args.work)
    # The serial case on each of two cores, for the 2-rank runs' ratios
    onCore = {}
    if 1 in args.ranks and 2 in args.ranks and (os.cpu_count() or 1) >= 2:
        for factor in args.factors:
            for core in (0, 1):
                onCore[(factor, core)] = prepare("trajectory", n, args.steps, parcels, L, 1,
                                                 factor, args.work, "_core%d" % core, core)
    # The serial case twice side by side (with 2 ranks or more, on a
    # machine of 2 cores or more)
    twins = {}
    if 1 in args.ranks and any(r > 1 for r in args.ranks) and (os.cpu_count() or 1) > 1:
        for factor in args.factors:
            twins[factor] = [prepare("trajectory", n, args.steps, parcels, L, 1, factor,
                                     args.work, "_twin%d" % k) for k in range(2)]
    best = {}
    bestTwins = {}
    order = list(cases.items()) + [((f, 1, "core%d" % c), case)
                                   for (f, c), case in onCore.items()]
    runs = {key: [] for key, _ in order}    # every round's row of each case
    for k in range(args.repeat):
        # every other round in the reverse order: a steady drift of the
        # machine's speed then reaches the two runs of a ratio alike
        for key, case in (order if k % 2 == 0 else order[::-1]):
            row = measure(case)
            runs[key].append(row)
            if key not in best or row["solver"] < best[key]["solver"]:
                best[key] = row
        for factor, pair in twins.items():
            row = measureTwins(pair)
            if factor not in bestTwins or row["solver"] < bestTwins[factor]["solver"]:
                bestTwins[factor] = row

    serialCost = {}
    for factor in args.factors:
        serial = None
        for ranks in args.ranks:
            none = best[(factor, ranks, "none")]
            for model in models[1:]:
                r = best[(factor, ranks, model)]
                if ranks == 1 and model == "trajectory":
                    serial = r["meanMax"]
                    serialCost[factor] = serial/n
                ratio = r["cpuMax"]/serial if serial else float("nan")
                busiest = r["meanMax"]/serial if serial else float("nan")
                copies = r["copiesMax"] if ranks > 1 else 0
                own = r["ownMax"] if ranks > 1 else n
                print("| %g d | %d | %s | %.1f - %.1f | %.2f | %.1f | %.2f | %.1f | %.1f | %.1f | %.2f | %d | %d | %.3f | %d | %d / %d |"
                      % (0.1*factor, ranks, model, 1e3*r["meanMin"], 1e3*r["meanMax"], busiest,
                         1e3*r["cpuMax"], ratio, 1e3*r["exchangeMax"],
                         1e3*r["solver"], 1e3*none["solver"], r["solver"]/none["solver"],
                         own, copies, copies/own, r["bytesMax"] if ranks > 1 else 0,
                         r["replicated"] if ranks > 1 else 0, r["steps"]), flush=True)

    # The ratios of each round's runs (minutes apart at most, where the
    # fastest runs of two cases may come from different rounds)
    print()
    print("Ratios within each round (%d rounds): median, and the range" % args.repeat)
    print()
    print("| step | ranks | busiest / serial: median | range | busiest / serial on its core: "
          "median | range | x none: median | range |")
    print("|---|---:|---:|---|---:|---|---:|---|")
    for factor in args.factors:
        serialRuns = runs.get((factor, 1, "trajectory"))
        for ranks in args.ranks:
            if ranks == 1:
                continue
            traj = runs[(factor, ranks, "trajectory")]
            none = runs[(factor, ranks, "none")]
            busiest = sorted(t["meanMax"]/s["meanMax"] for t, s in zip(traj, serialRuns)) \
                if serialRuns else []
            xnone = sorted(t["solver"]/o["solver"] for t, o in zip(traj, none))
            same = []
            if ranks == 2 and (factor, 0) in onCore:
                c0, c1 = runs[(factor, 1, "core0")], runs[(factor, 1, "core1")]
                same = sorted(max(t["rankMeans"][0]/a["meanMax"], t["rankMeans"][1]/b["meanMax"])
                              for t, a, b in zip(traj, c0, c1))
            print("| %g d | %d | %s | %s | %s | %s | %.2f | %.2f - %.2f |"
                  % (0.1*factor, ranks,
                     "%.2f" % statistics.median(busiest) if busiest else "-",
                     "%.2f - %.2f" % (busiest[0], busiest[-1]) if busiest else "-",
                     "%.2f" % statistics.median(same) if same else "-",
                     "%.2f - %.2f" % (same[0], same[-1]) if same else "-",
                     statistics.median(xnone), xnone[0], xnone[-1]), flush=True)
    if onCore:
        print()
        print("The serial case on each core, fastest run [ms/step]: "
              + ", ".join("%g d: %.1f / %.1f" % (0.1*f, 1e3*best[(f, 1, "core0")]["meanMax"],
                                                  1e3*best[(f, 1, "core1")]["meanMax"])
                          for f in args.factors if (f, 0) in onCore))

    if bestTwins:
        print()
        print("The serial case alone and with a twin alongside (the same case run at the same "
              "time, on the other core): the model's CPU per step")
        print()
        print("| step | serial alone [ms/step] | with a twin alongside [ms/step] | slowdown "
              "| 2 ranks: busiest / serial with a twin |")
        print("|---|---:|---:|---:|---:|")
        for factor, twin in bestTwins.items():
            alone = best[(factor, 1, "trajectory")]["meanMax"]
            two = best.get((factor, 2, "trajectory"))
            print("| %g d | %.1f | %.1f | %.2f | %s |"
                  % (0.1*factor, 1e3*alone, 1e3*twin["meanMax"], twin["meanMax"]/alone,
                     "%.2f" % (two["meanMax"]/twin["meanMax"]) if two else "-"), flush=True)

    for factor, cost in serialCost.items():
        s = vmax*dilute.DT*factor
        H = 2*0.5*dilute.D + 2*1.5*s
        four = best.get((factor, 4, "trajectory"))
        if four is None:
            continue
        W = effectiveWidth(four["copiesMax"]/four["ownMax"], L)
        Lp, rows = project(cost, W)
        print()
        print("Projection, 1e6 parcels (box %.3f m), step %g d: serial cost %.2f us per parcel-step "
              "(measured), copies within W = %.2f mm of a subdomain (from the copies on 4 ranks; "
              "halo width H = %.2f mm); exchange: %d exchanges with %d neighbours and %d "
              "reductions a step, %g us a message, %g GB/s"
              % (Lp, 0.1*factor, 1e6*cost, 1e3*W, 1e3*H, EXCHANGES, NEIGHBOURS, REDUCTIONS,
                 1e6*LATENCY, BANDWIDTH/1e9))
        print()
        print("| ranks | own per rank | copies / own | compute [ms/step] | exchange [ms/step] "
              "| model per rank [ms/step] |")
        print("|---:|---:|---:|---:|---:|---:|")
        for P, own, f, comp, comm, tot in rows:
            print("| %d | %d | %.2f | %.2f | %.3f | %.2f |" % (P, own, f, comp, comm, tot))


if __name__ == "__main__":
    main()
