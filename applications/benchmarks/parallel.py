#!/usr/bin/python3
"""Parallel benchmark (not a test): the dilute scene of dilute.py with N
parcels (default 1e5) on 1 and 2 ranks (decomposePar simple slabs, mpirun),
collisionModel none and trajectory. Prints per-step times (the master's
ExecutionTime from the end of the first step to the end of the last) and
the speedups.

    source etc/bashrc && /usr/bin/python3 applications/benchmarks/parallel.py
        [--size 1e5] [--steps 20] [--repeat 3] [--work DIR]

Each case runs --repeat times (default 3) and the fastest run counts: on
a shared virtual machine single runs scatter by +-30%. Measure on an
otherwise idle machine: the speedup of 2 ranks needs both cores.
"""

import argparse
import os
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "scripts"))
import dilute  # noqa: E402
import trajectoryCase as tc  # noqa: E402


def run(model, n, steps, parcels, L, nProcs, work, repeat=1):
    name, coeffs = dilute.MODELS[model]
    cells = max(1, int(round(L/dilute.CELL)))
    case = tc.BoxCase(
        os.path.join(work, "N%d_%s_np%d" % (n, model, nProcs)), size=(L, L, L),
        cells=(cells, cells, cells), deltaT=dilute.DT, endTime=steps*dilute.DT,
        writeInterval=10*steps + 1000, collisionModel=name, coeffs=coeffs,
        patchInteraction=dilute.REBOUND)
    case.write(parcels)
    case.prepare()
    best = None
    for _ in range(repeat):
        if nProcs > 1:
            case.solveParallel(nProcs, reconstruct=False)
        else:
            case.solve()
        ex = [float(x) for x in dilute.EXEC.findall(case.log)]
        perStep = (ex[-1] - ex[0])/(len(ex) - 1)
        best = perStep if best is None else min(best, perStep)
    return best


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--size", type=float, default=1e5)
    ap.add_argument("--steps", type=int, default=20)
    ap.add_argument("--repeat", type=int, default=3,
                    help="runs of each case; the fastest counts (default 3)")
    ap.add_argument("--work", default=os.path.join(tempfile.gettempdir(), "trajectoryParallelBench"))
    args = ap.parse_args()
    n = int(args.size)
    parcels, L = dilute.scene(n)
    rows = []
    for model in ("none", "trajectory"):
        t1 = run(model, n, args.steps, parcels, L, 1, args.work, args.repeat)
        t2 = run(model, n, args.steps, parcels, L, 2, args.work, args.repeat)
        rows.append((model, t1, t2))
    print("| N | model | 1 rank [ms/step] | 2 ranks [ms/step] | speedup |")
    print("|---:|---|---:|---:|---:|")
    for model, t1, t2 in rows:
        print("| %d | %s | %.1f | %.1f | %.2f |" % (n, model, 1e3*t1, 1e3*t2, t1/t2))


if __name__ == "__main__":
    main()
