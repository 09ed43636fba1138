#!/usr/bin/python3
"""Parcels of N particles against the exact run of the particles (issue 14).

The same gas of 1728 particles (d = 1 mm, 2500 kg/m3) is carried by parcels
of N = 1, 8, 27, 64 particles (1728/N parcels of nParticle N), each scene's
parcels on their own random lattice with Maxwellian velocities rescaled to
the particles' initial <v^2> (same solid fraction, same energy per unit
mass). Reference: the exact event-driven run of the 1728 single particles
(applications/reference/hardSphereReference, no time step).

Scenes
  cooling   homogeneous cooling, solid fraction 0.05, pair e = 0.9, mu = 0,
            walls e = 1, mu = 0, no gravity, to 1.5 Haff times.
            Error: relative L2 error of the history of <v^2> (granular
            temperature per unit mass) at the 10 output times.
  gravity   a box 24 x 24 x 48 mm of the same gas (solid fraction 0.033,
            Maxwellian 0.3 m/s) under gravity, pair and walls e = 0.9, mu =
            0, 0.05 s. Errors: relative L2 error of the <v^2> history and RMS
            error of the centre-of-mass height history / d.
  cooling+friction  the cooling scene with mu = 0.3 (pair), rotation on:
            what friction does (mu is not scaled); error of the translational
            <v^2> history and of the rotational one, (d/2)^2 <w^2> ... per
            unit mass as (2/5) r^2 <w^2> where r is the particles' radius.

Variants at each N (icoUncoupledKinematicParcelFoam, fluid at rest):
  trajectory            parcels equivalentVolume, scaleRestitution true (3
                        seeds of the parcels' scene: mean and spread)
  trajectory unscaled   scaleRestitution false
  pairCollision         pairSpringSliderDashpot + wallLocalSpringSliderDashpot
                        with useEquivalentSize yes (volumeFactor 1), E = 1e6 Pa,
                        collisionResolutionSteps 4, alpha 0.075 (e 0.90; the
                        elbow tutorial's calibration of this model, b = 1.5)
Run time: the solver's ExecutionTime (CPU s).

Noise: a finite gas cools with noise. In Haff's law T0/T = u^2, u = 1 +
t/tau, each collision advances u by a random amount (its dissipation is
exponentially distributed over the collisions of a Maxwellian gas), so after
C collisions sigma_T/T = 2 (u - 1)/u sqrt(2/C) (tests/solver/test_parcels.py);
the table gives it at the end for each trajectory run (C: its own pair
collisions plus the reference's).

Writes doc/parcels/{table.md,results.json,cooling.png,errors.png}.

    /usr/bin/python3 applications/studies/parcels.py [--work DIR]
        [--scenes cooling gravity friction] [--replot]

Needs `source etc/bashrc` and ./Allwmake.
"""

import argparse
import json
import math
import os
import random
import re
import subprocess
import sys
import time

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "applications", "scripts"))
from trajectoryCase import BoxCase, Parcel, set_nParticle  # noqa: E402
from collisionsDat import read_collisions  # noqa: E402

DOC = os.path.join(ROOT, "doc", "parcels")
REFERENCE = os.path.join(ROOT, "build", "applications", "reference", "hardSphereReference")
D, RHO, RHO_FLUID = 0.001, 2500.0, 1.2
NPART = 1728
NOPAIR = False
SIZES = [1, 8, 27, 64]
ALPHA = 0.075


# -- scenes -------------------------------------------------------------------
def positions(rng, n, L, dp):
    """n centres on a jittered lattice in the box L, at least dp + 0.2 D apart
    and dp/2 + ... from the walls."""
    vol = L[0] * L[1] * L[2]
    s = (vol / n) ** (1 / 3)
    while True:
        counts = [int(L[k] // s) for k in range(3)]
        if counts[0] * counts[1] * counts[2] >= n:
            break
        s *= 0.98
    assert s - 0.2 * D > dp, "scene too dense for parcels of d_p = %g" % dp
    sites = [(i, j, k) for i in range(counts[0]) for j in range(counts[1]) for k in range(counts[2])]
    rng.shuffle(sites)
    return [tuple((L[c] - counts[c] * s) / 2 + (st[c] + 0.5) * s + rng.uniform(-0.1 * D, 0.1 * D)
                  for c in range(3)) for st in sites[:n]]


def velocities(rng, n, sigma, meanSquare=None):
    U = np.array([[rng.gauss(0, sigma) for _ in range(3)] for _ in range(n)])
    U -= U.mean(axis=0)
    if meanSquare is not None:
        U *= math.sqrt(meanSquare / (U ** 2).sum(axis=1).mean())
    return [tuple(u) for u in U]


def scene(name, N, seed, meanSquare=None):
    if name in ("cooling", "friction"):
        nu = 0.05
        Lc = (NPART * math.pi / 6 * D ** 3 / nu) ** (1 / 3)
        L, sigma = (Lc, Lc, Lc), 1 / math.sqrt(3)
    else:
        L, sigma = (0.024, 0.024, 0.048), 0.3
    n = NPART // N
    rng = random.Random(1000 * seed + N)
    xs = positions(rng, n, L, D * N ** (1 / 3))
    Us = velocities(rng, n, sigma, meanSquare)
    return [Parcel(x, u, d=D, rho=RHO) for x, u in zip(xs, Us)], L


SETTINGS = {
    "cooling": dict(e=0.9, mu=0.0, wallE=1.0, wallMu=0.0, g=(0, 0, 0), nOut=10),
    "friction": dict(e=0.9, mu=0.3, wallE=1.0, wallMu=0.0, g=(0, 0, 0), nOut=10),
    "gravity": dict(e=0.9, mu=0.0, wallE=0.9, wallMu=0.0, g=(0, 0, -9.81), nOut=10, tEnd=0.05),
}


def haff_tau(L, meanSquare, e):
    nu = NPART * math.pi / 6 * D ** 3 / (L[0] * L[1] * L[2])
    g0 = (1 - nu / 2) / (1 - nu) ** 3
    return math.sqrt(math.pi) * D / (4 * (1 - e * e) * nu * g0 * math.sqrt(meanSquare / 3))


# -- runs ---------------------------------------------------------------------
def write_scene(path, parcels):
    with open(path, "w") as f:
        for p in parcels:
            f.write(" ".join(repr(c) for c in p.x + p.U + p.omega + (p.d, p.rho)) + "\n")


def stats(U, W, X, r):
    """<v^2>, (2/5) r^2 <w^2> (twice the rotational energy per unit mass of
    spheres of radius r spinning at w), z of the centre of mass."""
    return (float((U ** 2).sum(axis=1).mean()), float(0.4 * r ** 2 * (W ** 2).sum(axis=1).mean()),
            float(X[:, 2].mean()))


def read_states(path, col0, r=D / 2):
    """{t: (U, W, X)} from a states file (trajectoryParcels -dump columns)."""
    rows = {}
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            v = [float(x) for x in line.split()]
            rows.setdefault(v[0], []).append(v)
    out = {}
    for t, lines in rows.items():
        a = np.array(lines)
        out[t] = stats(a[:, col0 + 3:col0 + 6], a[:, col0 + 6:col0 + 9], a[:, col0:col0 + 3], r)
    return out


def run_reference(work, name, st, parcels, L, times):
    path = os.path.join(work, name, "reference")
    os.makedirs(path, exist_ok=True)
    write_scene(os.path.join(path, "scene.dat"), parcels)
    geff = [g * (1 - RHO_FLUID / RHO) for g in st["g"]]
    args = [REFERENCE, "-scene", "scene.dat", "-box"] + ["%r" % c for c in L] + [
        "-e", repr(st["e"]), "-mu", repr(st["mu"]), "-wallE", repr(st["wallE"]),
        "-wallMu", repr(st["wallMu"]), "-g"] + ["%r" % c for c in geff] + [
        "-rotation", "1", "-times"] + ["%r" % t for t in times] + [
        "-out", "states.dat", "-counts", "counts.dat"]
    t0 = time.time()
    subprocess.run(args, cwd=path, check=True, capture_output=True)
    wall = time.time() - t0
    s = read_states(os.path.join(path, "states.dat"), 3)
    counts = np.atleast_2d(np.loadtxt(os.path.join(path, "counts.dat")))
    return {"times": sorted(s), "s": [s[t] for t in sorted(s)], "pair": counts[:, 1].tolist(),
            "runTime": wall}


def pair_coeffs(e_alpha, wall_alpha, mu, crs=4):
    return {
        "maxInteractionDistance": 1.2 * D * 4,
        "writeReferredParticleCloud": "no",
        "pairModel": "pairSpringSliderDashpot",
        "pairSpringSliderDashpotCoeffs": {
            "useEquivalentSize": "yes", "volumeFactor": 1, "alpha": e_alpha, "b": 1.5,
            "mu": mu, "cohesionEnergyDensity": 0, "collisionResolutionSteps": crs},
        "wallModel": "wallLocalSpringSliderDashpot",
        "wallLocalSpringSliderDashpotCoeffs": {
            "useEquivalentSize": "yes", "volumeFactor": 1, "collisionResolutionSteps": crs,
            "walls": {"youngsModulus": 1e6, "poissonsRatio": 0.35, "alpha": wall_alpha,
                      "b": 1.5, "mu": 0, "cohesionEnergyDensity": 0}},
    }


class StudyCase(BoxCase):
    """BoxCase with youngsModulus 1e6 (pairCollision's stiffness)."""

    def _writeCloud(self):
        super()._writeCloud()
        path = os.path.join(self.path, "constant", "kinematicCloudProperties")
        text = open(path).read()
        text = re.sub(r"youngsModulus\s+1e8;", "youngsModulus   1e6;", text, 1)
        open(path, "w").write(text)


def execution_time(log):
    m = re.findall(r"^ExecutionTime = (\S+) s", log, re.M)
    return float(m[-1])


def run_variant(work, name, st, N, variant, seed, parcels, L, tEnd):
    nOut = st["nOut"]
    steps = 2 if not variant.startswith("pair") else 1
    dt = tEnd / nOut / steps
    if name == "gravity" and not variant.startswith("pair"):
        dt = tEnd / nOut / 10          # the solver's gravity is first order in dt
        steps = 10
    kw = dict(size=L, cells=(4, 4, 4) if name != "gravity" else (4, 4, 8), deltaT=dt,
              endTime=tEnd, writeInterval=steps, g=st["g"],
              forces=["gravity"] if any(st["g"]) else [])
    path = os.path.join(work, name, "N%d_%s_seed%d" % (N, variant, seed))
    if variant in ("traj", "unscaled"):
        coeffs = {"e": st["e"], "mu": st["mu"], "scaleRestitution": variant == "traj",
                  "walls": {"walls": {"e": st["wallE"], "mu": st["wallMu"]}}}
        case = StudyCase(path, collisionModel="trajectory", coeffs=coeffs, **kw)
    else:
        case = StudyCase(path, collisionModel="pairCollision",
                         coeffs=pair_coeffs(ALPHA, ALPHA if st["wallE"] < 1 else 0.0, st["mu"],
                                            12 if variant == "pair12" else 4), **kw)
    case.write(parcels)
    case.prepare()
    set_nParticle(case, [float(N)] * len(parcels))
    case.solve()
    case._run(["trajectoryParcels", "-dump", "parcels.dat"], "trajectoryParcels.dump")
    # spin energy of the coarse spheres (radius d_p/2: their collisions
    # act on it), of the particles at N = 1
    s = read_states(os.path.join(case.path, "parcels.dat"), 3, D / 2 * N ** (1 / 3))
    pair = None
    if not variant.startswith("pair"):
        pair = [row["sumPair"] for row in read_collisions(case)]
    return {"times": sorted(s), "s": [s[t] for t in sorted(s)], "pair": pair,
            "runTime": execution_time(case.log), "dt": dt}


def errors(run, ref, name):
    a, r = np.array(run["s"]), np.array(ref["s"])
    if len(a) != len(r):
        raise RuntimeError("output times differ")
    out = {"errT": float(np.sqrt(((a[:, 0] - r[:, 0]) ** 2).sum() / (r[:, 0] ** 2).sum())),
           "endT": float(a[-1, 0] / r[-1, 0] - 1)}
    if name == "gravity":
        out["errZ"] = float(np.sqrt(((a[:, 2] - r[:, 2]) ** 2).mean()) / D)
    if name == "friction":
        out["errRot"] = float(np.sqrt(((a[:, 1] - r[:, 1]) ** 2).sum() / (r[:, 1] ** 2).sum()))
        out["endRot"] = float(a[-1, 1] / r[-1, 1] - 1) if r[-1, 1] > 0 else float("nan")
    if run.get("pair") and name != "gravity":
        u = math.sqrt(r[0, 0] / r[-1, 0])
        C = run["pair"][-1]
        Cr = ref["pair"][-1]
        out["sigmaEnd"] = float(2 * (u - 1) / u * math.sqrt(2 / max(C, 1) + 2 / max(Cr, 1)))
    return out


def study(work, names):
    results = {}
    for name in names:
        st = SETTINGS[name]
        particles, L = scene(name, 1, seed=0)
        ms0 = float(np.mean([sum(c * c for c in p.U) for p in particles]))
        tEnd = st.get("tEnd") or round(1.5 * haff_tau(L, ms0, st["e"]), 4)
        times = [tEnd * k / st["nOut"] for k in range(st["nOut"] + 1)]
        print("== %s: %d particles, box %s, tEnd %g s" % (name, NPART, L, tEnd))
        ref = run_reference(work, name, st, particles, L, times)
        print("   reference: %d pair collisions, %.2f s" % (ref["pair"][-1], ref["runTime"]))
        res = {"reference": ref, "tEnd": tEnd, "L": L, "runs": []}
        for N in SIZES:
            variants = [("traj", s) for s in ((1, 2, 3) if N > 1 else (1,))]
            if N > 1:
                variants.append(("unscaled", 1))
            if name != "friction" and not NOPAIR:
                variants.append(("pair", 1))
                if N > 1:
                    variants.append(("pair12", 1))
            for variant, seed in variants:
                parcels, _ = scene(name, N, seed, meanSquare=ms0) if N > 1 else (particles, L)
                run = run_variant(work, name, st, N, variant, seed, parcels, L, tEnd)
                run.update(errors(run, ref, name), N=N, variant=variant, seed=seed)
                res["runs"].append(run)
                print("   N %-3d %-9s seed %d  cpu %7.2f s  errT %.3f  end T/Tref-1 %+.3f%s%s" % (
                    N, variant, seed, run["runTime"], run["errT"], run["endT"],
                    "  errZ/d %.3f" % run["errZ"] if "errZ" in run else "",
                    "  errRot %.3f end %+.3f" % (run["errRot"], run["endRot"]) if "errRot" in run else ""))
                sys.stdout.flush()
        results[name] = res
    return results


# -- report -------------------------------------------------------------------
LABEL = {"traj": "trajectory (scaleRestitution true)", "unscaled": "trajectory, scaleRestitution false",
         "pair": "pairCollision useEquivalentSize, crs 4", "pair12": "pairCollision useEquivalentSize, crs 12"}


def summarise(rs, key):
    v = [r[key] for r in rs if key in r]
    if not v:
        return "-"
    if len(v) == 1:
        return "%.3f" % v[0]
    return "%.3f +- %.3f" % (np.mean(v), np.std(v, ddof=1))


def table(results, elapsed):
    L = ["# Parcels of N particles against the exact run of the particles\n",
         "Generated by `applications/studies/parcels.py%s` in %.0f s (wall clock). %d particles "
         "d = 1 mm carried by %s parcels of N = %s particles; errors against the exact "
         "event-driven run of the single particles. Run time: the solver's ExecutionTime "
         "(CPU s). trajectory: 3 seeds of the parcels' scene for N > 1 (mean +- standard "
         "deviation); sigma: the expected noise of the end temperature (Haff, counts of "
         "collisions).\n" % ("".join(" " + a for a in sys.argv[1:]), elapsed, NPART, "/".join(str(NPART // n) for n in SIZES),
                               "/".join(map(str, SIZES)))]
    for name, res in results.items():
        ref = res["reference"]
        L.append("## %s\n" % name)
        L.append("Reference: %d pair collisions, to %g s.\n" % (ref["pair"][-1], res["tEnd"]))
        cols = ["errT", "endT"] + (["errZ"] if name == "gravity" else []) + \
            (["errRot", "endRot"] if name == "friction" else []) + \
            (["sigmaEnd"] if name != "gravity" else [])
        names = {"errT": "err <v^2>(t) (rel. L2)", "endT": "end <v^2>/ref - 1",
                 "errZ": "err z_cm(t) / d (RMS)", "errRot": "err rotational (rel. L2)",
                 "endRot": "end rotational/ref - 1", "sigmaEnd": "sigma end (noise)"}
        L.append("| N | parcels | variant | dt [s] | run time [s] | " +
                 " | ".join(names[c] for c in cols) + " |")
        L.append("|---|---|---|---|---|" + "---|" * len(cols))
        groups = {}
        for r in res["runs"]:
            groups.setdefault((r["N"], r["variant"]), []).append(r)
        for (N, v), rs in groups.items():
            L.append("| %d | %d | %s | %.3g | %s | %s |" % (
                N, NPART // N, LABEL[v], rs[0]["dt"], summarise(rs, "runTime"),
                " | ".join(summarise(rs, c) for c in cols)))
        L.append("")
    return "\n".join(L)


def plots(results):
    if "cooling" in results:
        res = results["cooling"]
        ref = res["reference"]
        fig, ax = plt.subplots(figsize=(7, 5))
        r0 = np.array(ref["s"])[:, 0]
        ax.plot(ref["times"], r0 / r0[0], "k-", lw=2.5, label="exact, %d particles" % NPART)
        colours = {1: "C0", 8: "C1", 27: "C2", 64: "C3"}
        styles = {"traj": "-", "unscaled": "--", "pair": ":", "pair12": "-."}
        for r in res["runs"]:
            a = np.array(r["s"])[:, 0]
            if r["seed"] != 1 or a[-1] > 10 * a[0]:
                continue        # one seed; runs that blew up are in the table
            ax.plot(r["times"], a / r0[0], styles[r["variant"]], color=colours[r["N"]], marker=".",
                    label="N = %d, %s" % (r["N"], LABEL[r["variant"]]))
        ax.set_yscale("log")
        ax.set_xlabel("t [s]")
        ax.set_ylabel("<v^2> / <v^2>_0")
        ax.set_title("Homogeneous cooling carried by parcels of N particles", fontsize=10)
        ax.legend(fontsize=6)
        ax.grid(True, which="both", alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(DOC, "cooling.png"), dpi=110)
        plt.close(fig)
    fig, axes = plt.subplots(1, len(results), figsize=(5.5 * len(results), 4.6), squeeze=False)
    markers = {"traj": "o", "unscaled": "s", "pair": "^", "pair12": "v"}
    for ax, (name, res) in zip(axes[0], results.items()):
        for v in ("traj", "unscaled", "pair", "pair12"):
            rs = [r for r in res["runs"] if r["variant"] == v]
            if not rs:
                continue
            ax.loglog([max(r["runTime"], 0.01) for r in rs], [min(max(r["errT"], 1e-4), 10) for r in rs],
                      markers[v], label=LABEL[v])
            for r in rs:
                if r["seed"] == 1:
                    ax.annotate("N=%d" % r["N"], (max(r["runTime"], 0.01), min(max(r["errT"], 1e-4), 10)),
                                fontsize=6,
                                textcoords="offset points", xytext=(3, 3))
        ax.set_xlabel("solver run time (CPU s)")
        ax.set_ylabel("relative L2 error of <v^2>(t) (runs that blew up at 10)")
        ax.set_title(name, fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    if not NOPAIR:     # without pairCollision the plot compares nothing
        fig.savefig(os.path.join(DOC, "errors.png"), dpi=110)
    plt.close(fig)


def main():
    global NPART, NOPAIR, DOC
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--work", default=os.path.join(ROOT, "build", "studies", "parcels"))
    ap.add_argument("--scenes", nargs="+", default=["cooling", "gravity", "friction"],
                    choices=["cooling", "gravity", "friction"])
    ap.add_argument("--replot", action="store_true")
    ap.add_argument("--particles", type=int, default=NPART,
                    help="particles of the gas (default %d; divisible by the sizes)" % NPART)
    ap.add_argument("--noPair", action="store_true", help="no pairCollision runs")
    ap.add_argument("--doc", default=DOC, help="output folder (default doc/parcels)")
    ap.add_argument("--sizes", nargs="+", type=int, default=SIZES,
                    help="particles per parcel (divisors of %d)" % NPART)
    args = ap.parse_args()
    SIZES[:] = args.sizes
    NPART, NOPAIR, DOC = args.particles, args.noPair, args.doc
    os.makedirs(DOC, exist_ok=True)
    jpath = os.path.join(DOC, "results.json")
    t0 = time.time()
    if args.replot:
        data = json.load(open(jpath))
        results, elapsed = data["results"], data["elapsed"]
    else:
        results = study(args.work, args.scenes)
        elapsed = time.time() - t0
        json.dump({"results": results, "elapsed": elapsed}, open(jpath, "w"), indent=0)
    open(os.path.join(DOC, "table.md"), "w").write(table(results, elapsed))
    plots(results)
    print(open(os.path.join(DOC, "table.md")).read())


if __name__ == "__main__":
    main()
