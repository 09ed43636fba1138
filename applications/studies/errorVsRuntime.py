#!/usr/bin/python3
"""Error against run time of the collision models, against an exact reference.

Scenes (built once by the functions scene_* below, reused by every variant):

  cooling   homogeneous cooling of N spheres (default 1000) in a walled box,
            pair e = 0.9, mu = 0, walls e = 1, mu = 0, no gravity.
            Norm: relative L2 error of the granular-temperature history
            T(t) = m<v^2>/3 at the output times against the exact
            reference; Haff's law fitted (tau measured vs predicted).
  gravity   a box of spheres moving at random under gravity (e = 0.9,
            walls e = 0.9, mu = 0). Norm: RMS end-position error / d.
  falling   a first-tutorial-like scene: a cloud of spheres at rest falls
            into the bottom of a box and bounces (e = 0.9, walls e = 0.9,
            mu = 0). Norms: relative collision-count error (pair + wall;
            the trajectory model counts them, pairCollision cannot) and the
            RMS end-position error / d (every model).

Exact reference: applications/reference/hardSphereReference (event-driven,
no time step; with gravity, pairs in the free-fall frame and parabolic wall
contacts solved exactly). Gravity in the reference is the acceleration the
parcels feel, g (1 - rho_fluid/rho_p) (the gravity force of OpenFOAM).

Variants, each at several time steps, run through icoUncoupledKinematicParcel-
Foam (trajectoryCase.BoxCase, no fluid forces):
  trajectory ordered      (exact, time-ordered events)
  trajectory single pass  (ordered false)
  pairCollision           pairSpringSliderDashpot + wallLocalSpringSlider-
                          Dashpot at several youngsModulus (E) and
                          collisionResolutionSteps (crs); alpha calibrated
                          from a head-on pair so that e matches.
and without OpenFOAM:
  trajectory core alone   the physics core (hardSphere's StepResolver) on
                          the same scene at the same time steps
                          (build/applications/coreScene/coreScene): what the
                          model costs without OpenFOAM's tracking
  LIGGGHTS                the DEM engine of CFDEMcoupling (Debian's
                          liggghts, run serially; liggghtsCase.py writes
                          its data file and input script from the same
                          scene): Hertz-Mindlin (pair_style gran model hertz
                          tangential history) with the scene's e and mu, E =
                          1e7, 1e8, 1e9 Pa, dt = T_R/5, T_R/10, T_R/20 of the
                          Rayleigh time T_R (--liggghts-fractions), box
                          planes as mesh-free walls, gravity g (1 -
                          rho_f/rho_p) as the reference; cooling and gravity
                          scenes. Installed with apt-get (as root) when
                          missing; --no-liggghts skips it.
Run time: CPU time of the process that does the work, start-up and output
included: the solver's ExecutionTime (CPU s, last line of its log), the
process CPU time of coreScene (clock_gettime, printed by it) and of the
liggghts process (user + system, from wait4; LIGGGHTS' own "Loop time" is
stored beside it). The machine may be shared, CPU time is less disturbed by
other jobs than the wall clock; wall clock times are stored in results.json.
Cost per particle-step: run time / (spheres x steps), a step being the
solver's time step times its sub-cycles for pairCollision, the time step
for the trajectory model, LIGGGHTS' own time step.

Writes doc/errorVsRuntime/{cooling,gravity,falling,haff}.png, table.md,
summary.md and results.json.

    /usr/bin/python3 applications/studies/errorVsRuntime.py [--large]
        [--work DIR] [--replot] [--scenes cooling gravity falling]
        [--no-liggghts] [--liggghts-fractions 5 10 20 ...] [--out DIR]

Needs `source etc/bashrc` and ./Allwmake (plugin, trajectoryParcels,
build/applications/reference/hardSphereReference,
build/applications/coreScene/coreScene). The LIGGGHTS input files stay in
the work folder (default build/cases/errorVsRuntime/<scene>/liggghts_*), and
one set per scene is copied to doc/errorVsRuntime/liggghts/.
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
from trajectoryCase import BoxCase, Parcel, pair_collision_coeffs  # noqa: E402
from collisionsDat import read_collisions  # noqa: E402
import liggghtsCase  # noqa: E402

DOC = os.path.join(ROOT, "doc", "errorVsRuntime")
REFERENCE = os.path.join(ROOT, "build", "applications", "reference", "hardSphereReference")
CORE = os.path.join(ROOT, "build", "applications", "coreScene", "coreScene")
LIGGGHTS_E = (1e7, 1e8, 1e9)
LIGGGHTS_FRACTIONS = (5, 10, 20)    # dt = T_R / fraction
RHO_FLUID = 1.2          # BoxCase's rhoInf: the gravity force uses g (1 - rhoc/rho)
D = 0.001                # sphere diameter [m]
RHO = 2500.0
POISSON = 0.35
FLOOR = 1e-16            # errors below this are plotted at this value


# -- a BoxCase with the stiffness of pairCollision as a parameter --------------
class StudyCase(BoxCase):
    """BoxCase with youngsModulus/poissonsRatio of constantProperties set
    (BoxCase writes 1e8/0.35); nothing else changed."""

    def __init__(self, *args, youngsModulus=1e8, poissonsRatio=POISSON, **kw):
        super().__init__(*args, **kw)
        self.youngsModulus = youngsModulus
        self.poissonsRatio = poissonsRatio

    def _writeCloud(self):
        super()._writeCloud()
        path = os.path.join(self.path, "constant", "kinematicCloudProperties")
        with open(path) as f:
            text = f.read()
        text = re.sub(r"youngsModulus\s+1e8;", "youngsModulus   %r;" % float(self.youngsModulus), text, 1)
        text = re.sub(r"poissonsRatio\s+0.35;", "poissonsRatio   %r;" % float(self.poissonsRatio), text, 1)
        with open(path, "w") as f:
            f.write(text)


def pair_coeffs(E, crs, alpha, wallAlpha, mu=0.0, wallMu=0.0):
    """pairCollisionCoeffs as the stock hopper tutorial's, walls with the
    particles' stiffness."""
    return pair_collision_coeffs(1.2 * D, alpha, mu, youngs_modulus=E, poissons_ratio=POISSON,
                                 resolution_steps=crs, wall_alpha=wallAlpha, wall_mu=wallMu)


def execution_time(log):
    m = re.findall(r"^ExecutionTime = (\S+) s\s+ClockTime = (\S+) s", log, re.M)
    if not m:
        raise RuntimeError("no ExecutionTime in the log")
    return float(m[-1][0]), float(m[-1][1])


# -- scenes ---------------------------------------------------------------------
def maxwellian(rng, sigma):
    return tuple(rng.gauss(0.0, sigma) for _ in range(3))


def lattice_positions(rng, n, lower, upper, spacing, jitter):
    """n jittered lattice sites in [lower, upper] (sphere centres), random
    order, no overlaps (spacing - 2 jitter > d)."""
    counts = [int((upper[k] - lower[k]) // spacing) for k in range(3)]
    sites = [(i, j, k) for i in range(counts[0]) for j in range(counts[1]) for k in range(counts[2])]
    if len(sites) < n:
        raise ValueError("scene: %d sites for %d spheres" % (len(sites), n))
    rng.shuffle(sites)
    out = []
    for s in sites[:n]:
        out.append(tuple(lower[k] + (s[k] + 0.5) * spacing + rng.uniform(-jitter, jitter)
                         for k in range(3)))
    return out


def remove_drift(parcels):
    n = len(parcels)
    mean = [sum(p.U[k] for p in parcels) / n for k in range(3)]
    for p in parcels:
        p.U = tuple(p.U[k] - mean[k] for k in range(3))


def scene_cooling(large):
    n = 4000 if large else 1000
    nu = 0.05
    L = (n * math.pi / 6 * D ** 3 / nu) ** (1.0 / 3.0)
    rng = random.Random(1)
    xs = lattice_positions(rng, n, (0, 0, 0), (L, L, L), L / math.ceil((n) ** (1 / 3.0) + 0.5), 0.1 * D)
    parcels = [Parcel(x, maxwellian(rng, 1 / math.sqrt(3)), d=D, rho=RHO) for x in xs]
    remove_drift(parcels)
    nuActual = n * math.pi / 6 * D ** 3 / L ** 3
    g0 = (1 - nu / 2) / (1 - nu) ** 3
    m = RHO * math.pi / 6 * D ** 3
    T0 = temperature_of([p.U for p in parcels], m)
    e = 0.9
    tau = 1.0 / (4 * (1 - e * e) * nuActual * g0 * math.sqrt(T0 / m) / (math.sqrt(math.pi) * D))
    tEnd = round(1.5 * tau, 3)
    return dict(name="cooling", parcels=parcels, size=(L, L, L), cells=(4, 4, 4) if not large else (6, 6, 6),
                g=(0, 0, 0), e=e, mu=0.0, wallE=1.0, wallMu=0.0, tEnd=tEnd, nOut=15,
                trajDt=[tEnd / 15 / k for k in ((1, 3, 10) if not large else (1, 3, 10, 30))],
                # (E, crs, dts): pairCollision's cost is set by its sub-cycles
                # (contact time / crs), nearly independent of dt
                pairVariants=[(1e6, 4, [tEnd / 15, tEnd / 150]), (1e6, 12, [tEnd / 15]),
                              (1e7, 4, [tEnd / 15])]
                + ([(1e7, 12, [tEnd / 15]), (1e8, 12, [tEnd / 15])] if large else []),
                liggghts=True,
                haff=dict(tau=tau, nu=nuActual, g0=g0, T0=T0))


def scene_gravity(large):
    n = 600 if large else 200
    L = (0.01, 0.01, 0.02)
    rng = random.Random(2)
    xs = lattice_positions(rng, n, (0, 0, 0), L, 2.0 * D, 0.3 * D)
    parcels = [Parcel(x, maxwellian(rng, 0.3), d=D, rho=RHO) for x in xs]
    tEnd = 0.02
    return dict(name="gravity", parcels=parcels, size=L, cells=(4, 4, 8), g=(0, 0, -9.81),
                e=0.9, mu=0.0, wallE=0.9, wallMu=0.0, tEnd=tEnd, nOut=10,
                trajDt=[tEnd / 10 / k for k in ((1, 4, 20, 100) if not large else (1, 4, 20, 100, 400))],
                pairVariants=[(E, crs, [tEnd / 10, tEnd / 100]) for E in (1e6, 1e7, 1e8) for crs in (4, 12)],
                liggghts=True)


def scene_falling(large):
    n = 400 if large else 150
    L = (0.012, 0.012, 0.03)
    rng = random.Random(3)
    xs = lattice_positions(rng, n, (0.001, 0.001, 0.015), (0.011, 0.011, 0.029), 1.7 * D, 0.2 * D)
    parcels = [Parcel(x, (rng.gauss(0, 0.01), rng.gauss(0, 0.01), 0.0), d=D, rho=RHO) for x in xs]
    tEnd = 0.08
    return dict(name="falling", parcels=parcels, size=L, cells=(4, 4, 10), g=(0, 0, -9.81),
                e=0.9, mu=0.0, wallE=0.9, wallMu=0.0, tEnd=tEnd, nOut=8,
                trajDt=[tEnd / 8 / k for k in ((1, 4, 20, 100) if not large else (1, 4, 20, 100, 400))],
                pairVariants=[(E, crs, [tEnd / 8, tEnd / 80] if E * crs < 1e9 else [tEnd / 8])
                              for E in (1e6, 1e7, 1e8) for crs in (4, 12)],
                liggghts=False)


SCENES = {"cooling": scene_cooling, "gravity": scene_gravity, "falling": scene_falling}


# -- states and norms -----------------------------------------------------------
def temperature_of(U, m):
    return m * sum(u[0] ** 2 + u[1] ** 2 + u[2] ** 2 for u in U) / (3 * len(U))


def as_arrays(states):
    """{t: [Parcel]} -> sorted times, X (nt, N, 3), U (nt, N, 3)."""
    times = sorted(states)
    X = np.array([[p.x for p in states[t]] for t in times])
    U = np.array([[p.U for p in states[t]] for t in times])
    return np.array(times), X, U


def read_dump(path):
    out = {}
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            v = line.split()
            p = Parcel(x=v[3:6], U=v[6:9], omega=v[9:12], d=v[12], rho=v[13])
            p.origId = int(v[2])
            out.setdefault(float(v[0]), []).append(p)
    for t in out:
        out[t].sort(key=lambda p: p.origId)
    return out


def norms(scene, times, X, U, pairCount, wallCount, ref):
    m = RHO * math.pi / 6 * D ** 3
    # match output times to the reference's (written time names are rounded)
    idx = [int(np.argmin(np.abs(ref["times"] - t))) for t in times]
    if not np.allclose(ref["times"][idx], times, rtol=1e-6, atol=1e-12):
        raise RuntimeError("output times do not match the reference")
    T = m * (U ** 2).sum(axis=2).mean(axis=1) / 3
    Tref = ref["T"][idx]
    out = {"T": T.tolist(), "times": list(map(float, times))}
    out["errT"] = float(np.sqrt(((T - Tref) ** 2).sum() / (Tref ** 2).sum()))
    dx = X[-1] - ref["X"][-1]
    out["errX"] = float(np.sqrt((dx ** 2).sum(axis=1).mean()) / D)
    dX = X - ref["X"][idx]
    out["errXhist"] = (np.sqrt((dX ** 2).sum(axis=2).mean(axis=1)) / D).tolist()
    out["errX1"] = out["errXhist"][1]   # at the first output time after 0
    if pairCount is not None:
        out["errCount"] = float(abs(pairCount + wallCount - ref["pair"] - ref["wall"])
                                / (ref["pair"] + ref["wall"]))
        out["errPairCount"] = float(abs(pairCount - ref["pair"]) / max(ref["pair"], 1))
        out["pair"], out["wall"] = int(pairCount), int(wallCount)
    return out


# -- runs -----------------------------------------------------------------------
def g_effective(scene):
    return tuple(gk * (1 - RHO_FLUID / RHO) for gk in scene["g"])


def run_reference(scene, work):
    path = os.path.join(work, scene["name"], "reference")
    os.makedirs(path, exist_ok=True)
    with open(os.path.join(path, "scene.dat"), "w") as f:
        f.write("# x y z Ux Uy Uz omegax omegay omegaz d rho\n")
        for p in scene["parcels"]:
            f.write(" ".join(repr(c) for c in p.x + p.U + p.omega + (p.d, p.rho)) + "\n")
    dtOut = scene["tEnd"] / scene["nOut"]
    times = [dtOut * k for k in range(0, scene["nOut"] + 1)]
    args = [REFERENCE, "-scene", "scene.dat", "-box"] + ["%r" % c for c in scene["size"]] + [
        "-e", repr(scene["e"]), "-mu", repr(scene["mu"]), "-wallE", repr(scene["wallE"]),
        "-wallMu", repr(scene["wallMu"]), "-g"] + ["%r" % c for c in g_effective(scene)] + [
        "-times"] + ["%r" % t for t in times] + ["-out", "states.dat", "-counts", "counts.dat"]
    t0 = time.time()
    r = subprocess.run(args, cwd=path, capture_output=True, text=True)
    wall = time.time() - t0
    if r.returncode != 0:
        raise RuntimeError("reference failed: %s %s" % (r.stdout, r.stderr))
    print("   ", r.stdout.strip())
    states = read_dump(os.path.join(path, "states.dat"))
    tt, X, U = as_arrays(states)
    counts = np.loadtxt(os.path.join(path, "counts.dat"))
    m = RHO * math.pi / 6 * D ** 3
    return {"times": tt, "X": X, "U": U, "T": m * (U ** 2).sum(axis=2).mean(axis=1) / 3,
            "pair": int(counts[-1, 1]), "wall": int(counts[-1, 2]), "runTime": wall}


def collision_totals(case):
    last = read_collisions(case)[-1]
    return (last["sumPair"], last["sumWall"])


def run_variant(scene, work, family, dt, ref, E=1e8, crs=None, alphas=None):
    nOut = scene["nOut"]
    dtOut = scene["tEnd"] / nOut
    steps = int(round(dtOut / dt))
    label = {"ordered": "trajectory", "single": "trajectory single pass"}.get(
        family, "pairCollision E=%g crs=%d" % (E, crs or 0))
    name = "%s_dt%.3g" % (family if family != "pair" else "pair_E%g_crs%d" % (E, crs), dt)
    kw = dict(size=scene["size"], cells=scene["cells"], deltaT=dtOut / steps,
              endTime=scene["tEnd"], writeInterval=steps, g=scene["g"],
              forces=["gravity"] if any(scene["g"]) else [])
    if family in ("ordered", "single"):
        coeffs = {"e": scene["e"], "mu": scene["mu"],
                  "walls": {"walls": {"e": scene["wallE"], "mu": scene["wallMu"]}}}
        if family == "single":
            coeffs["ordered"] = False
        case = StudyCase(os.path.join(work, scene["name"], name), collisionModel="trajectory",
                         coeffs=coeffs, **kw)
    else:
        alpha = alphas["pair"]
        wallAlpha = alphas["wall"] if scene["wallE"] < 1 else 0.0
        case = StudyCase(os.path.join(work, scene["name"], name), collisionModel="pairCollision",
                         coeffs=pair_coeffs(E, crs, alpha, wallAlpha, scene["mu"], scene["wallMu"]),
                         youngsModulus=E, **kw)
    states = case.run(scene["parcels"])
    cpu, clock = execution_time(case.log)
    times, X, U = as_arrays(states)
    counts = collision_totals(case) if family != "pair" else (None, None)
    res = norms(scene, times, X, U, counts[0], counts[1], ref)
    sub = re.findall(r"(\d+) move-collide subCycles", case.log)
    subCycles = int(sub[-1]) if sub else 1
    res.update(family=family, label=label, dt=dt, E=E, crs=crs, runTime=cpu, clockTime=clock,
               subCycles=subCycles,
               particleSteps=len(scene["parcels"]) * steps * nOut * subCycles)
    res["costPerParticleStep"] = cpu / res["particleSteps"]
    print("    %-34s dt %-9.3g cpu %7.2f s  errT %.3e  errX %.3e  errCount %s" % (
        label, dt, cpu, res["errT"], res["errX"],
        "%.3e" % res["errCount"] if "errCount" in res else "-"))
    sys.stdout.flush()
    return res


def output_times(scene):
    dtOut = scene["tEnd"] / scene["nOut"]
    return [dtOut * k for k in range(0, scene["nOut"] + 1)]


def run_core(scene, work, dt, ref):
    """The physics core alone (coreScene) on the reference's scene.dat."""
    path = os.path.join(work, scene["name"], "core_dt%.3g" % dt)
    os.makedirs(path, exist_ok=True)
    sceneFile = os.path.join(work, scene["name"], "reference", "scene.dat")
    args = [CORE, "-scene", sceneFile, "-box"] + ["%r" % c for c in scene["size"]] + [
        "-e", repr(scene["e"]), "-mu", repr(scene["mu"]), "-wallE", repr(scene["wallE"]),
        "-wallMu", repr(scene["wallMu"]), "-g"] + ["%r" % c for c in g_effective(scene)] + [
        "-dt", repr(dt), "-times"] + ["%r" % t for t in output_times(scene)] + [
        "-out", "states.dat", "-counts", "counts.dat"]
    t0 = time.time()
    r = subprocess.run(args, cwd=path, capture_output=True, text=True)
    wall = time.time() - t0
    with open(os.path.join(path, "log.coreScene"), "w") as f:
        f.write(" ".join(args) + "\n" + r.stdout + r.stderr)
    if r.returncode != 0:
        raise RuntimeError("coreScene failed: %s %s" % (r.stdout, r.stderr))
    m = re.search(r"^cpu (\S+) s, particle-steps (\d+)", r.stdout, re.M)
    cpu, particleSteps = float(m.group(1)), int(m.group(2))
    times, X, U = as_arrays(read_dump(os.path.join(path, "states.dat")))
    counts = np.atleast_2d(np.loadtxt(os.path.join(path, "counts.dat")))
    res = norms(scene, times, X, U, counts[-1, 1], counts[-1, 2], ref)
    res.update(family="core", label="trajectory core alone", dt=dt, E=None, crs=None, runTime=cpu,
               clockTime=wall, subCycles=1, particleSteps=particleSteps,
               costPerParticleStep=cpu / particleSteps)
    print("    %-34s dt %-9.3g cpu %7.2f s  errT %.3e  errX %.3e  errCount %.3e" % (
        res["label"], dt, cpu, res["errT"], res["errX"], res["errCount"]))
    sys.stdout.flush()
    return res


def ensure_liggghts():
    """liggghts on PATH, installed with apt-get (as root) when missing."""
    if liggghtsCase.installed():
        return
    if os.geteuid() != 0:
        sys.exit("liggghts is not installed and this is not root: run as root "
                 "`apt-get update && apt-get install -y liggghts`, or pass --no-liggghts")
    print("installing liggghts (apt-get)")
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    for cmd in (["apt-get", "update"], ["apt-get", "install", "-y", "liggghts"]):
        r = subprocess.run(cmd, env=env, capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit("%s failed:\n%s" % (" ".join(cmd), (r.stdout + r.stderr)[-2000:]))
    if not liggghtsCase.installed():
        sys.exit("liggghts still not runnable after apt-get install")


def liggghts_dt(scene, E, fraction):
    """The largest dt <= T_R/fraction that divides the output interval."""
    tR = liggghtsCase.rayleigh_time(E, POISSON, RHO, D / 2)
    dtOut = scene["tEnd"] / scene["nOut"]
    perOut = int(math.ceil(dtOut / (tR / fraction) - 1e-9))
    return dtOut / perOut, perOut, tR


def run_liggghts(scene, work, E, fraction, ref):
    dt, perOut, tR = liggghts_dt(scene, E, fraction)
    path = os.path.join(work, scene["name"], "liggghts_E%g_TR%g" % (E, fraction))
    os.makedirs(path, exist_ok=True)
    liggghtsCase.write_data(os.path.join(path, "data.scene"), scene["parcels"], scene["size"],
                            title="scene %s" % scene["name"])
    liggghtsCase.write_input(os.path.join(path, "in.scene"), E, POISSON, scene["e"], scene["mu"],
                             scene["wallE"], scene["wallMu"], g_effective(scene), dt,
                             perOut * scene["nOut"], perOut, scene["size"])
    t0 = time.time()
    cpu, loop, _ = liggghtsCase.run(path)
    wall = time.time() - t0
    dump = liggghtsCase.read_dump(path, dt)
    times = np.array(sorted(dump))
    X = np.array([dump[t]["x"] for t in times])
    U = np.array([dump[t]["U"] for t in times])
    res = norms(scene, times, X, U, None, None, ref)
    n = len(scene["parcels"])
    res.update(family="liggghts", label="LIGGGHTS E=%g dt=T_R/%g" % (E, fraction), dt=dt, E=E,
               crs=None, fraction=fraction, rayleighTime=tR, runTime=cpu, loopTime=loop,
               clockTime=wall, subCycles=1, particleSteps=n * perOut * scene["nOut"],
               costPerParticleStep=cpu / (n * perOut * scene["nOut"]))
    print("    %-34s dt %-9.3g cpu %7.2f s (loop %.2f)  errT %.3e  errX %.3e" % (
        res["label"], dt, cpu, loop, res["errT"], res["errX"]))
    sys.stdout.flush()
    return res


def liggghts_restitution(work):
    """The e LIGGGHTS' Hertz-Mindlin gives for e = 0.9 (pair and wall) and
    e_wall = 1, at every E of the study (head-on, 1 m/s closing speed)."""
    rows = []
    for E in LIGGGHTS_E:
        for wallE in (0.9, 1.0):
            ePair, eWall, tc, tR = liggghtsCase.head_on_restitution(
                os.path.join(work, "liggghtsRestitution", "E%g_wallE%g" % (E, wallE)),
                E, POISSON, 0.9, wallE, D, RHO)
            rows.append({"E": E, "e": 0.9, "wallE": wallE, "ePair": ePair, "eWall": eWall,
                         "contactTime": tc, "rayleighTime": tR})
            print("    E %-6g e 0.9 -> e_pair %.4f; e_wall %g -> %.4f (T_R %.3g s, Hertz contact %.3g s)" % (
                E, ePair, wallE, eWall, tR, tc))
    return rows


# -- calibration of alpha against e (head-on pair, wall impact) -----------------
def calibrate(work, E=1e7, crs=24):
    """e of a head-on pair at 1 m/s closing speed and of a normal wall impact
    at 0.5 m/s, for several alpha; returns the table and the alphas for the
    target e by interpolation."""
    rows = []
    for alpha in (0.0, 0.02, 0.05, 0.08, 0.1, 0.15):
        L = (0.006, 0.006, 0.004)
        pair = [Parcel((0.002, 0.0015, 0.002), (0.5, 0, 0), d=D, rho=RHO),
                Parcel((0.0035, 0.0015, 0.002), (-0.5, 0, 0), d=D, rho=RHO),
                Parcel((0.0052, 0.0045, 0.002), (0.5, 0, 0), d=D, rho=RHO)]   # wall impact at x = L
        case = StudyCase(os.path.join(work, "calibration", "alpha%g" % alpha), size=L,
                         cells=(3, 3, 2), deltaT=1e-4, endTime=2e-3, writeInterval=20,
                         collisionModel="pairCollision",
                         coeffs=pair_coeffs(E, crs, alpha, alpha), youngsModulus=E)
        states = case.run(pair)
        end = states[max(states)]
        ePair = -(end[0].U[0] - end[1].U[0]) / 1.0
        eWall = -end[2].U[0] / 0.5
        rows.append((alpha, ePair, eWall))
        print("    alpha %-5g e_pair %.4f e_wall %.4f" % (alpha, ePair, eWall))
    a = np.array(rows)

    def alpha_for(col, e):
        es = a[:, col]
        order = np.argsort(es)
        return float(np.interp(e, es[order], a[order, 0]))
    return {"table": rows, "E": E, "crs": crs}, alpha_for


# -- Haff fit --------------------------------------------------------------------
def haff_fit(times, T):
    """tau from sqrt(T0/T) = 1 + t/tau (least squares through 1 at t = 0)."""
    t = np.asarray(times)
    y = np.sqrt(T[0] / np.asarray(T)) - 1
    return float((t * t).sum() / (t * y).sum())


# -- report ----------------------------------------------------------------------
PRIMARY = {"cooling": ("errT", "relative L2 error of T(t)"),
           "gravity": ("errX", "RMS end-position error / d"),
           "falling": ("errCount", "relative collision-count error")}
STYLE = {"ordered": ("C0", "o", "trajectory (ordered), OpenFOAM solver"),
         "single": ("C1", "s", "trajectory single pass"),
         "core": ("C9", "X", "trajectory core alone (coreScene)")}
PAIR_MARKERS = {4: "^", 12: "v", 24: "D"}
PAIR_COLOURS = {1e6: "C2", 1e7: "C3", 1e8: "C4"}
LIGGGHTS_COLOURS = {1e7: "C5", 1e8: "C6", 1e9: "C7"}


def group_of(r):
    """Plot group of a run: its family, with E (and crs) for the DEMs."""
    if r["family"] == "pair":
        return ("pair", r["E"], r["crs"])
    if r["family"] == "liggghts":
        return ("liggghts", r["E"], 0)
    return r["family"]


def group_style(g):
    if isinstance(g, tuple) and g[0] == "pair":
        return PAIR_COLOURS.get(g[1], "k"), PAIR_MARKERS.get(g[2], "x"), "-", \
            "pairCollision E=%g crs=%d" % (g[1], g[2])
    if isinstance(g, tuple):
        return LIGGGHTS_COLOURS.get(g[1], "k"), "*", "--", "LIGGGHTS Hertz-Mindlin E=%g" % g[1]
    c, mk, lab = STYLE[g]
    return c, mk, ("-." if g == "core" else "-"), lab


def plot_scene(name, runs, ref, path):
    keys = [PRIMARY[name]] + ([("errX", "RMS end-position error / d")] if name == "falling" else []) \
        + [("errX1", "RMS position error / d at t1 = %.3g s" % ref["times"][1])]
    fig, axes = plt.subplots(1, len(keys), figsize=(5.6 * len(keys), 4.8), squeeze=False)
    for ax, (key, title) in zip(axes[0], keys):
        groups = {}
        for r in runs:
            if key not in r:
                continue
            groups.setdefault(group_of(r), []).append(r)
        for g, rs in sorted(groups.items(), key=lambda kv: str(kv[0])):
            rs = sorted(rs, key=lambda r: r["dt"])
            x = [r["runTime"] for r in rs]
            y = [max(r[key], FLOOR) for r in rs]
            c, mk, ls, lab = group_style(g)
            ax.loglog(x, y, ls + mk, color=c, label=lab)
            for r, xi, yi in zip(rs, x, y):
                ax.annotate("T_R/%g" % r["fraction"] if r["family"] == "liggghts" else "%.2g" % r["dt"],
                            (xi, yi), fontsize=6, alpha=0.7, textcoords="offset points", xytext=(3, 3))
        ax.set_xlabel("run time (CPU s: solver ExecutionTime; coreScene, liggghts process)")
        ax.set_ylabel(title)
        ax.set_title("%s: %s (labels: dt [s] or LIGGGHTS dt)" % (name, title), fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_haff(scene, runs, ref, path):
    h = scene["haff"]
    t = np.asarray(ref["times"])
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    tt = np.linspace(0, t[-1], 200)
    ax.plot(tt, h["T0"] / (1 + tt / h["tau"]) ** 2 / h["T0"], "k--", label="Haff, predicted tau %.4g s" % h["tau"])
    tauRef = haff_fit(t, ref["T"])
    ax.plot(t, ref["T"] / ref["T"][0], "k-", lw=2, label="exact reference (fit tau %.4g s)" % tauRef)
    shown = set()
    for r in sorted(runs, key=lambda r: r["dt"]):
        key = (r["family"], r["E"], r["crs"])
        if key in shown:
            continue
        shown.add(key)
        ax.plot(r["times"], np.array(r["T"]) / ref["T"][0], ":", marker=".",
                label="%s, dt %.2g" % (r["label"], r["dt"]))
    ax.set_yscale("log")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("T / T0")
    ax.set_title("Homogeneous cooling, %d spheres, nu = %.3f, e = %.2g" % (
        len(scene["parcels"]), h["nu"], scene["e"]), fontsize=9)
    ax.legend(fontsize=6)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_divergence(name, runs, path):
    """RMS position error / d against time: how round-off and model errors
    grow in a chaotic many-body system."""
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    for r in sorted(runs, key=sort_key):
        if r["family"] == "pair" and r["dt"] != max(x["dt"] for x in runs if x["family"] == "pair"):
            continue
        if r["family"] == "liggghts" and r["dt"] != min(x["dt"] for x in runs
                                                         if x["family"] == "liggghts" and x["E"] == r["E"]):
            continue
        c = group_style(group_of(r))[0]
        ls = {"ordered": "-", "single": "--", "core": "-.", "liggghts": (0, (5, 1, 1, 1))}.get(r["family"], ":")
        ax.semilogy(r["times"][1:], np.maximum(r["errXhist"][1:], FLOOR), linestyle=ls, color=c, marker=".",
                    label="%s, dt %.2g" % (r["label"], r["dt"]), alpha=0.8)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("RMS position error / d")
    ax.set_title("%s: growth of the position error against the exact reference" % name, fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=5, ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def front(runs, key):
    """Pareto front (run time, error) of a set of runs."""
    pts = sorted(((r["runTime"], max(r[key], FLOOR)) for r in runs if key in r))
    out, best = [], math.inf
    for t, e in pts:
        if e < best:
            out.append((t, e))
            best = e
    return out


def sort_key(r):
    order = {"ordered": 0, "core": 1, "single": 2, "pair": 3, "liggghts": 4}
    return (order.get(r["family"], 9), r["E"] or 0, r["crs"] or 0, -r["dt"])


def compare(runs, key, ours="ordered", rival="pair", rivalTime="runTime"):
    """For every run of the rival family: speed-up of the cheapest run of
    ours (trajectory ordered through the solver, or the core alone) at least
    as accurate, and accuracy gain of the most accurate run of ours at most
    as expensive. rivalTime: the rival's time to compare with (runTime, or
    LIGGGHTS' loopTime); ours is always its runTime."""
    traj = [r for r in runs if r["family"] == ours and key in r]
    out = []
    for p in (r for r in runs if r["family"] == rival and key in r):
        pTime = p[rivalTime]
        eq = [t for t in traj if max(t[key], FLOOR) <= max(p[key], FLOOR)]
        speed = pTime / min(t["runTime"] for t in eq) if eq else None
        cheaper = [t for t in traj if t["runTime"] <= pTime]
        gain = max(p[key], FLOOR) / max(min(t[key] for t in cheaper), FLOOR) if cheaper else None
        out.append((p, speed, gain))
    return out


def fmt(x, spec="%.3g"):
    return "-" if x is None else spec % x


FAMILY_NAMES = {"ordered": "trajectory (solver)", "core": "trajectory core alone",
                "single": "trajectory single pass", "pair": "pairCollision", "liggghts": "LIGGGHTS"}


def range_of(values, spec="%.2e"):
    return "-" if not values else (spec % min(values)) + ".." + (spec % max(values))


def comparison_lines(runs, key):
    """Summary lines: every variant's error range, then each of ours
    (solver, core) against each rival (pairCollision, LIGGGHTS)."""
    fams = [f for f in ("ordered", "core", "single", "pair", "liggghts") if any(r["family"] == f for r in runs)]
    out = ["errors: " + ", ".join("%s %s" % (FAMILY_NAMES[f], range_of(
        [r[key] for r in runs if r["family"] == f and key in r])) for f in fams) + "."]
    for ours in ("ordered", "core"):
        for rival in ("pair", "liggghts"):
            cmp_ = compare(runs, key, ours, rival)
            if not cmp_ or not any(r["family"] == ours for r in runs):
                continue
            speeds = [x for _, x, _ in cmp_ if x is not None]
            gains = [g for _, _, g in cmp_ if g is not None]
            head = "%s against %s" % (FAMILY_NAMES[ours], FAMILY_NAMES[rival])
            if speeds:
                out.append("  - %s, at equal error (cheapest run at least as accurate as each %s run): "
                           "%.3gx..%.3gx faster (median %.3gx) over %d runs" % (
                               head, FAMILY_NAMES[rival], min(speeds), max(speeds), float(np.median(speeds)),
                               len(speeds))
                           + ("" if len(speeds) == len(cmp_) else
                              "; %d %s runs more accurate than every run of ours" % (
                                  len(cmp_) - len(speeds), FAMILY_NAMES[rival])))
            else:
                out.append("  - %s, at equal error: every %s run is more accurate than every run of ours"
                           % (head, FAMILY_NAMES[rival]))
            if gains:
                out.append("  - %s, at equal run time (most accurate run not slower than each %s run): "
                           "%.3gx..%.3gx smaller error (median %.3gx) over %d runs" % (
                               head, FAMILY_NAMES[rival], min(gains), max(gains), float(np.median(gains)),
                               len(gains))
                           + ("" if len(gains) == len(cmp_) else
                              "; %d %s runs faster than every run of ours" % (
                                  len(cmp_) - len(gains), FAMILY_NAMES[rival])))
            else:
                out.append("  - %s, at equal run time: every %s run is faster than every run of ours"
                           % (head, FAMILY_NAMES[rival]))
    return out


def headline_table(results):
    """One row per scene, norm and (ours, rival): at equal error, how much
    faster; at equal run time, how much more accurate (ranges, medians)."""
    out = ["| scene | norm | ours | against | at equal error, faster by | at equal run time, error smaller by |",
           "|---|---|---|---|---|---|"]

    def rng(v):
        if not v:
            return "-"
        return "%.3gx..%.3gx (median %.3gx)" % (min(v), max(v), float(np.median(v)))
    for name, sc in results.items():
        ref = sc["reference"]
        keys = [PRIMARY[name]] + [("errX1", "positions at t1 = %.3g s" % ref["times"][1])]
        for key, title in keys:
            for ours in ("ordered", "core"):
                for rival, rivalTime in (("pair", "runTime"), ("liggghts", "runTime"), ("liggghts", "loopTime")):
                    cmp_ = compare(sc["runs"], key, ours, rival, rivalTime)
                    if not cmp_:
                        continue
                    speeds = [x for _, x, _ in cmp_ if x is not None]
                    gains = [g for _, _, g in cmp_ if g is not None]
                    note = lambda v, what: "" if len(v) == len(cmp_) else " (%d of %d runs; the others %s)" % (
                        len(v), len(cmp_), what)
                    out.append("| %s | %s | %s | %s | %s%s | %s%s |" % (
                        name, title, FAMILY_NAMES[ours], FAMILY_NAMES[rival]
                        + (" (its Loop time)" if rivalTime == "loopTime" else " (process CPU)" if rival == "liggghts" else ""),
                        rng(speeds), note(speeds, "more accurate than all of ours"),
                        rng(gains), note(gains, "faster than all of ours")))
    return out


def write_report(results, calib, total, large, lrest=None):
    os.makedirs(DOC, exist_ok=True)
    lines = ["# Error against run time: table", "",
             "Generated by `applications/studies/errorVsRuntime.py%s` in %.0f s (all runs, wall "
             "clock). Run time: CPU s of the process doing the work (the solver's ExecutionTime; "
             "coreScene's and the liggghts process's CPU time, start-up and output included; LIGGGHTS' "
             "own Loop time in its own column). Cost: run time per particle-step (spheres x steps; "
             "pairCollision's steps are its sub-cycles). Errors against the exact "
             "event-driven reference `hardSphereReference`; %g means zero to double precision." % (
                 " --large" if large else "", total, FLOOR), ""]
    summ = ["# Error against run time: summary", ""]
    summ += ["Regenerated by `applications/studies/errorVsRuntime.py%s` (in the environment of "
             "`etc/bashrc`; `--large` for the larger form) in %%.0f s of wall clock. Plots:" % (" --large" if large else "")
             % total + " `cooling.png`, `haff.png`, `gravity.png`,"
             " `falling.png`; all numbers: [table.md](table.md).", ""]
    summ += ["Headline (generated): comparisons of the trajectory model, through the OpenFOAM solver and"
             " as its physics core alone, with pairCollision and LIGGGHTS, run by run (see the scenes below"
             " for how they are made).", ""] + headline_table(results) + [""]
    summ += ["pairCollision restitution calibration (head-on pair at 1 m/s, wall impact at 0.5 m/s,"
             " E = %g, crs = %d):" % (calib["E"], calib["crs"]), "",
             "| alpha | e pair | e wall |", "|---|---|---|"]
    summ += ["| %g | %.4f | %.4f |" % tuple(row) for row in calib["table"]]
    summ += ["", "alpha used: pairs %.4f, walls %.4f (for e = 0.9); walls with e = 1: alpha 0." % (
        calib["alphaPair"], calib["alphaWall"]), ""]
    if lrest:
        summ += ["LIGGGHTS restitution check (Hertz-Mindlin as the study sets it up; head-on pair at 1 m/s "
                 "closing speed, normal wall impact at 0.5 m/s, dt = T_R/20, input files in "
                 "`liggghts/restitution/`):", "",
                 "| E [Pa] | Rayleigh time T_R [s] | Hertz contact time at 1 m/s [s] | e set (pair) | e measured (pair) | e set (wall) | e measured (wall) |",
                 "|---|---|---|---|---|---|---|"]
        summ += ["| %g | %.3g | %.3g | %g | %.4f | %g | %.4f |" % (
            r["E"], r["rayleighTime"], r["contactTime"], r["e"], r["ePair"], r["wallE"], r["eWall"]) for r in lrest]
        summ.append("")
    for name, sc in results.items():
        ref = sc["reference"]
        key, title = PRIMARY[name]
        lines += ["## %s" % name, "", sc["description"], "",
                  "Reference: %d pair and %d wall collisions, %.2f s. err x(t1): RMS position error / d "
                  "at the first output time t1 = %.3g s." % (ref["pair"], ref["wall"], ref["runTime"], ref["times"][1]), ""]
        if name == "cooling":
            h = sc["haff"]
            lines += ["Haff's law: tau predicted %.4g s, fitted to the reference %.4g s (ratio %.3f)." % (
                h["tau"], h["tauRef"], h["tauRef"] / h["tau"]), ""]
        lines += ["| variant | dt [s] | sub-cycles | run time [s] | LIGGGHTS loop time [s] | particle-steps | "
                  "us / particle-step | err T(t) | err x_end / d | err x(t1) / d | err count | pair | wall |",
                  "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for r in sorted(sc["runs"], key=sort_key):
            lines.append("| %s | %.3g | %d | %.3g | %s | %.3g | %.3g | %.3e | %.3e | %.3e | %s | %s | %s |" % (
                r["label"], r["dt"], r["subCycles"], r["runTime"], fmt(r.get("loopTime"), "%.3g"),
                r["particleSteps"], 1e6 * r["costPerParticleStep"], r["errT"], r["errX"], r["errX1"],
                fmt(r.get("errCount"), "%.3e"), r.get("pair", "-"), r.get("wall", "-")))
        lines.append("")
        keys = [(key, title)] + ([("errX", "end positions")] if name == "falling" else []) \
            + [("errX1", "positions at the first output time t1 = %.3g s (before chaos)" % ref["times"][1])]
        summ += ["## %s (%s)" % (name, sc["description"]), ""]
        if name == "cooling":
            h = sc["haff"]
            tr = [r for r in sc["runs"] if r["family"] == "ordered"]
            lg = [r for r in sc["runs"] if r["family"] == "liggghts"]
            summ += ["- Haff's law: tau predicted %.4g s, fitted to the exact reference %.4g s "
                     "(ratio %.3f); trajectory runs: fitted tau %s s%s." % (
                         h["tau"], h["tauRef"], h["tauRef"] / h["tau"],
                         ", ".join("%.4g (dt %.2g)" % (haff_fit(r["times"], r["T"]), r["dt"]) for r in tr),
                         "; LIGGGHTS runs: %s s" % ", ".join("%.4g (E %g, T_R/%g)" % (
                             haff_fit(r["times"], r["T"]), r["E"], r["fraction"]) for r in lg) if lg else "")]
        costs = []
        for f in ("ordered", "core", "single", "pair", "liggghts"):
            c = [1e6 * r["costPerParticleStep"] for r in sc["runs"] if r["family"] == f]
            if c:
                costs.append("%s %s" % (FAMILY_NAMES[f], range_of(c, "%.3g")))
        summ.append("- cost per particle-step [us]: " + ", ".join(costs) + ".")
        for k, t in keys:
            cl = comparison_lines(sc["runs"], k)
            summ.append("- %s: %s" % (t, cl[0]))
            summ += cl[1:]
        summ.append("")
    with open(os.path.join(DOC, "table.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    return summ


def copy_liggghts_inputs(work, results):
    """The input script of one LIGGGHTS run per scene (the stiffest E,
    smallest dt; the others differ in E, timestep, thermo/dump interval and
    run) and the restitution checks (input and data), into
    doc/errorVsRuntime/liggghts/. The scenes' data files (their initial
    states, ~100 kB) stay in the work folder."""
    import shutil
    out = os.path.join(DOC, "liggghts")
    if os.path.isdir(out):
        shutil.rmtree(out)
    for name, sc in results.items():
        lg = [r for r in sc["runs"] if r["family"] == "liggghts"]
        if not lg:
            continue
        r = max(lg, key=lambda r: (r["E"], r["fraction"]))
        src = os.path.join(work, name, "liggghts_E%g_TR%g" % (r["E"], r["fraction"]))
        dst = os.path.join(out, name)
        os.makedirs(dst)
        shutil.copy(os.path.join(src, "in.scene"), dst)
    src = os.path.join(work, "liggghtsRestitution")
    if os.path.isdir(src):
        for d in sorted(os.listdir(src)):
            dst = os.path.join(out, "restitution", d)
            os.makedirs(dst)
            for f in ("in.scene", "data.scene"):
                shutil.copy(os.path.join(src, d, f), dst)


def main():
    global DOC
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--large", action="store_true", help="larger scenes, more variants")
    ap.add_argument("--work", default=os.path.join(ROOT, "build", "cases", "errorVsRuntime"))
    ap.add_argument("--scenes", nargs="+", default=list(SCENES), choices=list(SCENES))
    ap.add_argument("--replot", action="store_true", help="only redo plots/tables from results.json")
    ap.add_argument("--no-liggghts", action="store_true", help="skip the LIGGGHTS runs")
    ap.add_argument("--out", default=DOC, help="folder of the plots, tables and results.json "
                    "(default doc/errorVsRuntime)")
    ap.add_argument("--liggghts-fractions", nargs="+", type=float, default=list(LIGGGHTS_FRACTIONS),
                    metavar="F", help="LIGGGHTS time steps dt = T_R/F (default %s)" % " ".join(
                        "%g" % f for f in LIGGGHTS_FRACTIONS))
    args = ap.parse_args()
    DOC = os.path.abspath(args.out)
    for f in args.liggghts_fractions:
        if not f >= 1:
            ap.error("--liggghts-fractions: %g is not allowed (dt = T_R/F needs F >= 1)" % f)
    for exe in (REFERENCE, CORE):
        if not os.path.exists(exe):
            sys.exit("build it first (./Allwmake): %s missing" % exe)
    os.makedirs(DOC, exist_ok=True)
    resultsPath = os.path.join(DOC, "results.json")
    t0 = time.time()
    if args.replot:
        with open(resultsPath) as f:
            saved = json.load(f)
        calib, results, total, large = saved["calibration"], saved["scenes"], saved["total"], saved["large"]
        lrest = saved.get("liggghtsRestitution")
        refs = {}
        for name in results:
            ref = results[name]["reference"]
            refs[name] = {"times": np.array(ref["times"]), "T": np.array(ref["T"])}
    else:
        useLiggghts = not args.no_liggghts
        lrest = None
        if useLiggghts:
            ensure_liggghts()
            print("LIGGGHTS restitution check (Hertz-Mindlin, head-on pair and wall impact)")
            lrest = liggghts_restitution(args.work)
        print("calibration of pairCollision alpha against e")
        calib, alpha_for = calibrate(args.work)
        calib["alphaPair"] = alpha_for(1, 0.9)
        calib["alphaWall"] = alpha_for(2, 0.9)
        print("    alpha for e = 0.9: pairs %.4f, walls %.4f" % (calib["alphaPair"], calib["alphaWall"]))
        results, refs = {}, {}
        for name in args.scenes:
            scene = SCENES[name](args.large)
            print("scene %s: %d spheres, box %s, tEnd %g" % (name, len(scene["parcels"]), scene["size"], scene["tEnd"]))
            ref = run_reference(scene, args.work)
            refs[name] = ref
            runs = []
            for dt in scene["trajDt"]:
                for fam in ("ordered", "single"):
                    runs.append(run_variant(scene, args.work, fam, dt, ref))
                runs.append(run_core(scene, args.work, dt, ref))
            for E, crs, dts in scene["pairVariants"]:
                for dt in dts:
                    runs.append(run_variant(scene, args.work, "pair", dt, ref, E=E, crs=crs,
                                            alphas={"pair": calib["alphaPair"], "wall": calib["alphaWall"]}))
            if useLiggghts and scene["liggghts"]:
                for E in LIGGGHTS_E:
                    for frac in args.liggghts_fractions:
                        runs.append(run_liggghts(scene, args.work, E, frac, ref))
            desc = "%d spheres d = %g m, box %s m, e = %g, mu = %g, walls e = %g, mu = %g, g = %s, t = 0..%g s" % (
                len(scene["parcels"]), D, "x".join("%.4g" % c for c in scene["size"]), scene["e"], scene["mu"],
                scene["wallE"], scene["wallMu"], scene["g"], scene["tEnd"])
            results[name] = {"description": desc, "runs": runs,
                             "reference": {"pair": ref["pair"], "wall": ref["wall"], "runTime": ref["runTime"],
                                           "times": ref["times"].tolist(), "T": ref["T"].tolist()}}
            if name == "cooling":
                h = dict(scene["haff"])
                h["tauRef"] = haff_fit(ref["times"], ref["T"])
                results[name]["haff"] = h
                results[name]["nParcels"] = len(scene["parcels"])
        total = time.time() - t0
        large = args.large
        with open(resultsPath, "w") as f:
            json.dump({"calibration": calib, "scenes": results, "total": total, "large": large,
                       "liggghtsRestitution": lrest}, f, indent=1)
        copy_liggghts_inputs(args.work, results)
    for name, sc in results.items():
        plot_scene(name, sc["runs"], refs[name], os.path.join(DOC, name + ".png"))
        plot_divergence(name, sc["runs"], os.path.join(DOC, name + "_divergence.png"))
        if name == "cooling":
            h = sc["haff"]
            fake = {"parcels": [None] * sc.get("nParcels", 0), "haff": h, "e": 0.9}
            plot_haff(fake, sc["runs"], refs[name], os.path.join(DOC, "haff.png"))
    summ = write_report(results, calib, total, large, lrest)
    conclusions = os.path.join(DOC, "conclusions.md")
    if os.path.exists(conclusions):
        with open(conclusions) as f:
            summ = ["# Error against run time: summary", "", f.read().strip(), ""] + summ[2:]
    with open(os.path.join(DOC, "summary.md"), "w") as f:
        f.write("\n".join(summ) + "\n")
    print("total %.0f s; wrote %s" % (total, DOC))


if __name__ == "__main__":
    main()
