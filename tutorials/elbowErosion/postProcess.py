#!/usr/bin/python3
"""Erosion on the elbow of the elbowErosion case: pictures and summary table.

Usage:  ./postProcess.py [-case DIR] [-steelRho 7800] [-settle 0.02]

Reads (ASCII): constant/polyMesh/{points,faces,boundary} (patch elbowWall),
the erosion boundary fields of the written times, system/caseVariant,
constant/kinematicCloudProperties (SOI), log.DPMFoam(.flow) (cloud report,
ExecutionTime/ClockTime) and the trajectory model's collisions.dat.

Erosion fields on elbowWall (accumulated since the start of injection):
    kinematicCloudImpacts          impacts per face [-]          (trajectory)
    kinematicCloudErosionFinnie    eroded volume [m3], Finnie    (trajectory)
    kinematicCloudErosionOka       eroded mass [kg], Oka et al.  (trajectory)
    kinematicCloudErosionECRC      eroded mass [kg], E/CRC       (trajectory)
    kinematicCloudQ                eroded volume [m3], Finnie    (stock
                                   particleErosion; centre hits: 'none')
Finnie volumes are converted to mass with the steel density (-steelRho).

Normalisation ("per mass of sand"): the erosion accumulated over a window
[t0, tEnd] of the written times divided by the sand mass injected over the
same interval (the injector's 'mass introduced' in the log), with t0 the
first written time >= SOI + settle (default 0.02 s: the sand takes ~0.014 s
from the inlet to the bend), so the figure is the statistically steady
erosion ratio, not diluted by the sand still on its way to the bend. When
the run is too short for a window of >= 0.01 s, the whole run is used
(erosion at tEnd / all sand injected) and the summary says so.

Bend geometry (makeBlockMesh.py): centre of curvature (0, 0, R), inflow +x
at theta = 0 (x = 0), outflow +z at theta = 90 deg (x = R). Face position:
theta = bend angle along the elbow [deg], phi = circumferential angle [deg]
around the pipe axis: 0 outer wall (extrados, away from the centre of
curvature), +-180 inner wall (intrados), +90 the +y side, -90 the -y side.

Writes in the case directory:
    erosionMap.png      unrolled map (theta, phi) and 3D view of the elbow,
                        eroded mass per area per mass of sand [kg/m2 per kg]
    erosionVsAngle.png  eroded mass per degree of bend per mass of sand vs theta
    summary.md          the summary table (units stated)
    summary.json        the same figures, for Allrun -compare / -massLoading
"""

import argparse
import json
import math
import os
import re
import sys

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt                      # noqa: E402

# applications/scripts of the repository: from this file's place in the
# tutorial (../..), from a copy in the studies' run/<study>/<case>/ (the
# parent folders), or from $TRAJECTORY_COLLISION_DIR (etc/bashrc)
_d = os.path.dirname(os.path.abspath(__file__))
_roots = [os.environ.get("TRAJECTORY_COLLISION_DIR", "")]
while _d != os.path.dirname(_d):
    _roots.append(_d)
    _d = os.path.dirname(_d)
for _r in _roots:
    if _r and os.path.isfile(os.path.join(_r, "applications", "scripts", "collisionsDat.py")):
        sys.path.insert(0, os.path.join(_r, "applications", "scripts"))
        break
from collisionsDat import collisions_path, read_collisions_file, CollisionsDatError  # noqa: E402
from matplotlib.collections import PolyCollection    # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

PATCH = "elbowWall"
MODELS = [  # key, field, label, volume (m3) -> mass with steel density
    ("finnie", "kinematicCloudErosionFinnie", "Finnie", True),
    ("oka", "kinematicCloudErosionOka", "Oka", False),
    ("ecrc", "kinematicCloudErosionECRC", "E/CRC", False),
]
STOCK_Q = "kinematicCloudQ"
IMPACTS = "kinematicCloudImpacts"


# ------------------------------------------------------------ parsing -------
def stripHeader(text):
    """Text after the FoamFile header, comments removed."""
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    text = re.sub(r"//[^\n]*", "", text)
    i = text.find("FoamFile")
    if i >= 0:
        text = text[text.find("}", i) + 1:]
    return text


def readPoints(path):
    body = stripHeader(open(path).read())
    nums = re.findall(r"\(([-+0-9.eE]+)\s+([-+0-9.eE]+)\s+([-+0-9.eE]+)\)", body)
    return np.array(nums, dtype=float)


def readFaces(path, start, n):
    body = stripHeader(open(path).read())
    faces = re.findall(r"\d+\(([\d\s]+)\)", body)
    return [[int(i) for i in f.split()] for f in faces[start:start + n]]


def readBoundary(path, patch):
    body = stripHeader(open(path).read())
    m = re.search(r"\b%s\s*\{([^}]*)\}" % re.escape(patch), body)
    if not m:
        sys.exit("postProcess.py: patch %s not in %s" % (patch, path))
    d = m.group(1)
    nFaces = int(re.search(r"nFaces\s+(\d+)", d).group(1))
    startFace = int(re.search(r"startFace\s+(\d+)", d).group(1))
    return startFace, nFaces


def patchField(path, patch, n):
    """Values of a scalar field on a patch (None if absent)."""
    if not os.path.isfile(path):
        return None
    text = stripHeader(open(path).read())
    bf = text.find("boundaryField")
    m = re.search(r"\b%s\s*\{" % re.escape(patch), text[bf:])
    if not m:
        return None
    body = text[bf + m.end():]
    body = body[:body.find("}")]
    v = re.search(r"value\s+uniform\s+([-+0-9.eE]+)\s*;", body)
    if v:
        return np.full(n, float(v.group(1)))
    v = re.search(r"value\s+nonuniform\s+List<scalar>\s*(\d+)\s*\(([^)]*)\)", body)
    if v:
        vals = np.array(v.group(2).split(), dtype=float)
        if len(vals) == n:
            return vals
    return None


def dictValue(path, key):
    if not os.path.isfile(path):
        return None
    m = re.search(r"^\s*%s\s+([^;]+);" % re.escape(key),
                  stripHeader(open(path).read()), flags=re.M)
    return m.group(1).strip() if m else None


def timeDirs(case):
    out = []
    for d in os.listdir(case):
        try:
            t = float(d)
        except ValueError:
            continue
        if os.path.isdir(os.path.join(case, d)):
            out.append((t, d))
    return sorted(out)


def cpuAt(path, time):
    """The solver's ExecutionTime at the end of the first step that reaches
    time (None if the log ends before)."""
    t = None
    if not os.path.isfile(path):
        return None
    for line in open(path, errors="replace"):
        if line.startswith("Time = "):
            t = float(line.split()[2])
        elif line.startswith("ExecutionTime") and t is not None and t >= time - 1e-9:
            return float(line.split()[2])
    return None


def readLog(path):
    """Cloud report after each step: list of dict(t, added, mIn, mSys, nEsc, mEsc)
    and the last ExecutionTime / ClockTime."""
    steps, cur, t, inSystemFate = [], None, None, False
    cpu = clock = None
    if not os.path.isfile(path):
        return steps, cpu, clock
    for line in open(path, errors="replace"):
        if line.startswith("Time = "):
            t = float(line.split()[2])
            continue
        s = line.strip()
        if s == "Cloud: kinematicCloud":
            cur = dict(t=t, added=0, mIn=0.0, mSys=0.0, nEsc=0, mEsc=0.0, nSys=0)
            steps.append(cur)
        elif cur is not None and s.startswith("Current number of parcels"):
            cur["nSys"] = int(s.split("=")[1])
        elif cur is not None and s.startswith("Current mass in system"):
            cur["mSys"] = float(s.split("=")[1])
        elif cur is not None and s.startswith("- parcels added"):
            cur["added"] += int(s.split("=")[1])
        elif cur is not None and s.startswith("- mass introduced"):
            cur["mIn"] += float(s.split("=")[1])
        elif s.startswith("Parcel fate: system"):
            inSystemFate = True
        elif inSystemFate and s.startswith("- escape") and cur is not None:
            n, m = s.split("=")[1].split(",")
            cur["nEsc"], cur["mEsc"] = int(n), float(m)
            inSystemFate = False
        elif s.startswith("ExecutionTime"):
            m = re.match(r"ExecutionTime = ([0-9.eE+-]+) s\s+ClockTime = ([0-9.eE+-]+) s", s)
            if m:
                cpu, clock = float(m.group(1)), float(m.group(2))
    return steps, cpu, clock


def pressureIterations(path):
    """Time steps of a DPMFoam log and the linear-solver iterations of p in
    them (all correctors): (steps, iterations)."""
    nSteps = nIt = 0
    if not os.path.isfile(path):
        return 0, 0
    for line in open(path, errors="replace"):
        if line.startswith("Time = "):
            nSteps += 1
        elif "Solving for p," in line:
            m = re.search(r"No Iterations (\d+)", line)
            if m:
                nIt += int(m.group(1))
    return nSteps, nIt


def pressureSolver(case):
    """The p solver of the case: GAMG (system/fvSolution) or the one of
    system/pSolverVariant (Allrun -pSolver; "-algebraicPair" when its GAMG
    is agglomerated by the matrix coefficients)."""
    v = os.path.join(case, "system", "pSolverVariant")
    if os.path.isfile(v):
        text = open(v).read()
        m = re.search(r"^solver\s+(\w+);", text, re.M)
        pre = re.search(r"^\s+preconditioner\s+(\w+);", text, re.M)
        alg = re.search(r"^\s*agglomerator\s+algebraicPair;", text, re.M)
        if m:
            return (m.group(1) + ("-" + pre.group(1) if pre else "")
                    + ("-algebraicPair" if alg else ""))
    return "GAMG"


def stateAt(steps, t):
    """Cloud report of the last step with time <= t (+ tolerance)."""
    best = None
    for s in steps:
        if s["t"] is not None and s["t"] <= t + 1e-9:
            best = s
    return best


def readCollisions(case):
    try:
        rows = read_collisions_file(collisions_path(case, startTime="latest"))
    except CollisionsDatError:
        return None
    if not rows:
        return None
    d = rows[-1]
    out = {k[3:].lower(): d[k] for k in d if k.startswith("sum")}
    # the model's own CPU time, summed over the steps
    out["modelCpu"] = sum(row.get("cpu", 0.0) for row in rows)
    return out


# ------------------------------------------------------------ geometry ------
def faceGeometry(points, faces):
    """Centres and areas of the faces (triangle fan about the vertex mean)."""
    C, A = [], []
    for f in faces:
        p = points[f]
        pc = p.mean(axis=0)
        tri = [(p[i], p[(i + 1) % len(f)]) for i in range(len(f))]
        a = np.array([0.5 * np.linalg.norm(np.cross(u - pc, v - pc)) for u, v in tri])
        c = np.array([(u + v + pc) / 3.0 for u, v in tri])
        A.append(a.sum())
        C.append((a[:, None] * c).sum(0) / a.sum())
    return np.array(C), np.array(A)


def bendAngles(x, R):
    """theta (bend angle) and phi (around the pipe, 0 = outer) in degrees."""
    x = np.atleast_2d(x)
    dx, dy, dz = x[:, 0], x[:, 1], x[:, 2] - R
    theta = np.degrees(np.arctan2(dx, -dz))
    rho = np.hypot(dx, dz)
    phi = np.degrees(np.arctan2(dy, rho - R))
    return theta, phi


def wallSide(phi):
    a = abs(phi)
    if a <= 45:
        return "outer wall (extrados)"
    if a >= 135:
        return "inner wall (intrados)"
    return "side wall (%s y)" % ("+" if phi > 0 else "-")


def bendRadius(case):
    """R from the blockMeshDict comment written by makeBlockMesh.py."""
    txt = open(os.path.join(case, "system", "blockMeshDict")).read()
    m = re.search(r"bend centre \(0 0 ([0-9.eE+-]+)\)", txt)
    if m:
        return float(m.group(1))
    return 1.5 * 0.0254


# --------------------------------------------------------------- main -------
def fmt(x, p=3):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "-"
    return "%.*g" % (p, x)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("-case", default=os.path.dirname(os.path.abspath(__file__)))
    ap.add_argument("-steelRho", type=float, default=7800.0,
                    help="wall (steel) density for Finnie volume -> mass [kg/m3]")
    ap.add_argument("-settle", type=float, default=0.02,
                    help="window start >= SOI + settle [s]")
    ap.add_argument("-collect", choices=["compare", "massLoading", "parcels"],
                    help="tabulate the summary.json of the cases given (Allrun)")
    ap.add_argument("-elapsed", type=float, default=None,
                    help="-collect: wall time of the whole study [s]")
    ap.add_argument("cases", nargs="*", help="-collect: case directories")
    args = ap.parse_args()
    if args.collect:
        return collect(args)
    case = os.path.abspath(args.case)
    rhoW = args.steelRho

    variantFile = os.path.join(case, "system", "caseVariant")
    variant = dictValue(variantFile, "collisionModelName") or \
        dictValue(os.path.join(case, "constant", "kinematicCloudProperties"),
                  "collisionModelName")
    cloudProps = open(os.path.join(case, "constant", "kinematicCloudProperties")).read()
    SOI = float(re.search(r"\bSOI\s+([0-9.eE+-]+);", cloudProps).group(1))
    m = re.search(r"\bparcelsPerSecond(?:Value)?\s+([0-9.eE+-]+);", cloudProps)
    pps = dictValue(variantFile, "parcelsPerSecondValue") or (m.group(1) if m else "nan")

    # Mesh
    poly = os.path.join(case, "constant", "polyMesh")
    start, n = readBoundary(os.path.join(poly, "boundary"), PATCH)
    points = readPoints(os.path.join(poly, "points"))
    faces = readFaces(os.path.join(poly, "faces"), start, n)
    Cf, Af = faceGeometry(points, faces)
    R = bendRadius(case)
    theta, phi = bendAngles(Cf, R)
    iStart, nIn = readBoundary(os.path.join(poly, "boundary"), "inlet")
    _, Ain = faceGeometry(points, readFaces(os.path.join(poly, "faces"), iStart, nIn))
    inletArea = Ain.sum()

    # Times and fields
    times = [(t, d) for t, d in timeDirs(case) if t > 0]
    if not times:
        sys.exit("postProcess.py: no time directories in %s" % case)
    tEnd, dEnd = times[-1]

    def fieldAt(d, name):
        return patchField(os.path.join(case, d, name), PATCH, n)

    avail = [m for m in MODELS if fieldAt(dEnd, m[1]) is not None]
    source = "trajectory erosion fields"
    if not avail and fieldAt(dEnd, STOCK_Q) is not None \
            and np.any(fieldAt(dEnd, STOCK_Q) != 0):
        avail = [("finnie", STOCK_Q, "Finnie", True)]
        source = "stock particleErosion (kinematicCloudQ, centre hits)"
    if not avail:
        source = "none (no erosion field on %s)" % PATCH

    # Window
    t0, d0 = None, None
    for t, d in times:
        if t >= SOI + args.settle - 1e-9 and tEnd - t >= 0.01 - 1e-9:
            t0, d0 = t, d
            break
    steps, cpu, clock = readLog(os.path.join(case, "log.DPMFoam"))
    _, cpuF, clockF = readLog(os.path.join(case, "log.DPMFoam.flow"))
    nSteps, pIt = pressureIterations(os.path.join(case, "log.DPMFoam"))
    sEnd = stateAt(steps, tEnd)
    s0 = stateAt(steps, t0) if t0 is not None else None
    if t0 is not None and s0 is not None and all(fieldAt(d0, m[1]) is not None for m in avail):
        window = "steady window %g-%g s" % (t0, tEnd)
    else:
        t0, d0, s0 = SOI, None, None
        window = "whole run %g-%g s (too short for a steady window: underestimates)" % (SOI, tEnd)
    mSand = (sEnd["mIn"] - (s0["mIn"] if s0 else 0.0)) if sEnd else float("nan")
    nSand = (sEnd["added"] - (s0["added"] if s0 else 0)) if sEnd else 0

    def windowed(name):
        e = fieldAt(dEnd, name)
        if d0 is not None:
            e = e - fieldAt(d0, name)
        return e

    res = {}
    for key, field, label, isVol in avail:
        eTot = fieldAt(dEnd, field) * (rhoW if isVol else 1.0)      # kg per face
        eWin = windowed(field) * (rhoW if isVol else 1.0)
        perArea = eWin / Af / mSand                                 # kg/m2 per kg sand
        i = int(np.argmax(perArea))
        res[key] = dict(label=label, field=field, total=float(eTot.sum()),
                        window=float(eWin.sum()), ratio=float(eWin.sum() / mSand),
                        peak=float(perArea[i]), peakTheta=float(theta[i]),
                        peakPhi=float(phi[i]), peakSide=wallSide(phi[i]),
                        perArea=perArea, massFace=eWin / mSand)

    # Noise of the erosion map: the window cut in two halves at the written
    # time nearest its middle; each half's Finnie (or first model's) map per
    # area per mass of sand, their peaks, and the RMS difference of the two
    # maps relative to the RMS of the whole window's map
    halves = None
    if avail and d0 is not None:
        key, field, label, isVol = avail[0]
        inside = [(t, d) for t, d in times if t0 < t < tEnd]
        sM = None
        if inside:
            tM, dM = min(inside, key=lambda td: abs(td[0] - 0.5 * (t0 + tEnd)))
            sM = stateAt(steps, tM)
        if sM is not None and fieldAt(dM, field) is not None:
            conv = rhoW if isVol else 1.0
            eM = fieldAt(dM, field)
            a = (eM - fieldAt(d0, field)) * conv / Af / (sM["mIn"] - s0["mIn"])
            b = (fieldAt(dEnd, field) - eM) * conv / Af / (sEnd["mIn"] - sM["mIn"])
            whole = res[key]["perArea"]
            ia, ib = int(np.argmax(a)), int(np.argmax(b))
            halves = dict(model=label, t0=t0, tM=tM, tEnd=tEnd,
                          peak1=float(a[ia]), peak2=float(b[ib]),
                          theta1=float(theta[ia]), theta2=float(theta[ib]),
                          phi1=float(phi[ia]), phi2=float(phi[ib]),
                          peakSpread=float(abs(a[ia] - b[ib]) / (0.5 * (a[ia] + b[ib]))),
                          mapNoise=float(np.sqrt(np.mean((a - b) ** 2)) / np.sqrt(np.mean(whole ** 2))))

    impacts = fieldAt(dEnd, IMPACTS)
    impactsWin = windowed(IMPACTS) if impacts is not None else None
    coll = readCollisions(case)
    rhoAir = 1.2
    Uin = 20.0
    mAir = rhoAir * Uin * inletArea
    mdotSand = mSand / (tEnd - t0) if tEnd > t0 else float("nan")

    # Erosion history (trajectory Finnie or stock Q): per write interval
    history = []
    if avail:
        key, field, label, isVol = avail[0]
        prev = None
        for t, d in times:
            e = fieldAt(d, field)
            s = stateAt(steps, t)
            if e is None or s is None:
                continue
            cur = (t, e.sum() * (rhoW if isVol else 1.0), s["mIn"])
            if prev is not None and cur[2] > prev[2]:
                history.append((prev[0], t, (cur[1] - prev[1]) / (cur[2] - prev[2])))
            prev = cur

    # ---------------------------------------------------------- figures ----
    pngMap = os.path.join(case, "erosionMap.png")
    pngAng = os.path.join(case, "erosionVsAngle.png")
    if avail:
        plotMap(res, avail, faces, points, Cf, theta, phi, R, pngMap, variant, window)
        plotAngle(res, avail, theta, phi, pngAng, variant, window)

    # ---------------------------------------------------------- summary ----
    summ = dict(case=case, variant=variant, SOI=SOI, endTime=tEnd, window=window,
                t0=t0, parcelsPerSecond=float(pps), source=source,
                parcelsInjected=sEnd["added"] if sEnd else None,
                sandInjected=sEnd["mIn"] if sEnd else None,
                sandInSystem=sEnd["mSys"] if sEnd else None,
                sandEscaped=sEnd["mEsc"] if sEnd else None,
                parcelsEscaped=sEnd["nEsc"] if sEnd else None,
                sandWindow=mSand, parcelsWindow=nSand, sandRate=mdotSand,
                airRate=mAir, loading=mdotSand / mAir,
                cpuFlow=cpuF, clockFlow=clockF, cpu=cpu, clock=clock,
                cpuFirst=cpuAt(os.path.join(case, "log.DPMFoam"), SOI + 0.02),
                steps=nSteps, pIterations=pIt, pSolver=pressureSolver(case),
                impacts=float(impacts.sum()) if impacts is not None else None,
                impactsWindow=float(impactsWin.sum()) if impactsWin is not None else None,
                collisions=coll, history=history, halves=halves,
                nParticle=float(dictValue(variantFile, "nParticleValue") or 1),
                models={k: {kk: vv for kk, vv in v.items() if kk not in ("perArea", "massFace")}
                        for k, v in res.items()})
    json.dump(summ, open(os.path.join(case, "summary.json"), "w"), indent=1)
    writeSummary(summ, res, os.path.join(case, "summary.md"), rhoW)
    print(open(os.path.join(case, "summary.md")).read())
    print("postProcess.py: wrote summary.md, summary.json%s in %s"
          % (", erosionMap.png, erosionVsAngle.png" if avail else "", case))



def regenerated():
    """The line that names the command which wrote a table (Allrun sets it)."""
    cmd = os.environ.get("ELBOW_COMMAND", "./Allrun")
    return ("Regenerated by `cd tutorials/elbowErosion && %s` (machine: %s, %d cores).\n"
            % (cmd, cpuModel(), os.cpu_count() or 1))


def cpuModel():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "unknown CPU"


def writeSummary(s, res, path, rhoW):
    L = []
    L.append("# elbowErosion summary: collision model `%s`\n" % s["variant"])
    L.append(regenerated())
    L.append("Case `%s`; sand from SOI = %g s to endTime %g s. Erosion on patch "
             "`elbowWall` (the 90-degree bend), from %s.\n"
             % (os.path.basename(s["case"]), s["SOI"], s["endTime"], s["source"]))
    L.append("| quantity | value | unit |")
    L.append("| --- | --- | --- |")
    L.append("| parcels injected (nParticle %g) / escaped / in domain at end | %s / %s / %s | - |"
             % (s["nParticle"], s["parcelsInjected"], s["parcelsEscaped"],
                (s["parcelsInjected"] or 0) - (s["parcelsEscaped"] or 0)))
    L.append("| sand mass injected, whole run | %s | kg |" % fmt(s["sandInjected"]))
    L.append("| normalisation window | %s | - |" % s["window"])
    L.append("| sand mass injected in the window | %s | kg |" % fmt(s["sandWindow"]))
    L.append("| sand / air mass flow rate (loading) | %s / %s (%s %%) | kg/s |"
             % (fmt(s["sandRate"]), fmt(s["airRate"]), fmt(100 * s["loading"], 2)))
    if s["impacts"] is not None:
        L.append("| wall impacts on elbowWall, whole run / window | %d / %d | - |"
                 % (s["impacts"], s["impactsWindow"]))
    if s["collisions"]:
        c = s["collisions"]
        L.append("| trajectory collisions since SOI: pair / wall (all walls) | %d / %d | - |"
                 % (c.get("pair", 0), c.get("wall", 0)))
        if "modelCpu" in c:
            L.append("| trajectory model's own CPU, sand stage (collisions.dat) | %s | s |"
                     % fmt(c["modelCpu"], 3))
    L.append("| DPMFoam CPU (ExecutionTime) flow stage / sand stage | %s / %s | s |"
             % (fmt(s["cpuFlow"], 4), fmt(s["cpu"], 4)))
    L.append("| DPMFoam wall clock (ClockTime) flow stage / sand stage | %s / %s | s |"
             % (fmt(s["clockFlow"], 4), fmt(s["clock"], 4)))
    if s.get("steps"):
        L.append("| sand stage: time steps, CPU per step, p solver and its iterations per step | "
                 "%d, %s, %s %.1f | -, s, - |"
                 % (s["steps"], fmt(s["cpu"] / s["steps"], 3) if s["cpu"] else "-",
                    s["pSolver"], s["pIterations"] / s["steps"]))
    L.append("")
    L.append("Erosion (Finnie volume converted with the steel density %g kg/m3):\n" % rhoW)
    L.append("| model | eroded mass, whole run [kg] | eroded mass per mass of sand "
             "(window) [kg/kg] | peak eroded mass per area per mass of sand [kg/m2 per kg] "
             "| peak depth per kg of sand [um/kg] | peak at theta [deg] | peak at phi [deg] | wall |")
    L.append("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for key, _, label, _ in MODELS:
        r = res.get(key)
        if r is None:
            L.append("| %s | - | - | - | - | - | - | - |" % label)
        else:
            L.append("| %s | %s | %s | %s | %s | %.1f | %.0f | %s |"
                     % (label, fmt(r["total"]), fmt(r["ratio"]), fmt(r["peak"]),
                        fmt(1e6 * r["peak"] / rhoW), r["peakTheta"], r["peakPhi"],
                        r["peakSide"]))
    L.append("")
    L.append("theta: bend angle from the inlet end of the bend (0) to its outlet end "
             "(90 deg); phi: around the pipe, 0 = outer wall (extrados), +-180 = inner "
             "wall (intrados), +-90 = sides (+-y). Peak: the face of largest windowed "
             "eroded mass per face area. Depth = mass per area / steel density.\n")
    h = s.get("halves")
    if h:
        L.append("Noise of the erosion map (%s), the window in two halves %g-%g and %g-%g s: "
                 "peak %s at theta %.1f, phi %.0f and %s at theta %.1f, phi %.0f [kg/m2 per kg]; "
                 "peak spread |p1 - p2|/mean = %.1f %%; map noise RMS(half 1 - half 2)/RMS(window) "
                 "= %.2f.\n"
                 % (h["model"], h["t0"], h["tM"], h["tM"], h["tEnd"], fmt(h["peak1"]), h["theta1"],
                    h["phi1"], fmt(h["peak2"]), h["theta2"], h["phi2"], 100 * h["peakSpread"],
                    h["mapNoise"]))
    if s["history"]:
        L.append("Steadiness check (%s erosion per mass of sand injected, per write "
                 "interval; not shifted by the ~0.014 s transit):\n"
                 % next(iter(res.values()))["label"])
        L.append("| interval [s] | " + " | ".join("%g-%g" % (a, b) for a, b, _ in s["history"]) + " |")
        L.append("| --- |" + " --- |" * len(s["history"]))
        L.append("| kg/kg | " + " | ".join(fmt(v) for _, _, v in s["history"]) + " |")
        L.append("")
    L.append("Fields for ParaView (accumulated since SOI, latest time %g): "
             "kinematicCloudImpacts [-], kinematicCloudErosionFinnie [m3], "
             "kinematicCloudErosionOka [kg], kinematicCloudErosionECRC [kg] "
             "(trajectory); kinematicCloudQ [m3] (stock particleErosion, 'none'). "
             "Pictures: erosionMap.png, erosionVsAngle.png.\n" % s["endTime"])
    open(path, "w").write("\n".join(L))


def unwrap(a, ref):
    return ref + (a - ref + 180.0) % 360.0 - 180.0


def plotMap(res, avail, faces, points, Cf, theta, phi, R, path, variant, window):
    key = avail[0][0]
    r = res[key]
    val = r["perArea"]
    vmax = max(val.max(), 1e-300)
    cmap = plt.get_cmap("inferno")
    fig = plt.figure(figsize=(13, 5.2))
    gs = fig.add_gridspec(1, 3, width_ratios=[1.55, 1, 0.05], wspace=0.25)
    ax = fig.add_subplot(gs[0, 0])
    polys = []
    for f, ph0 in zip(faces, phi):
        tv, pv = bendAngles(points[f], R)
        polys.append(np.column_stack([tv, unwrap(pv, ph0)]))
    pc = PolyCollection(polys, array=val, cmap=cmap, edgecolors="face", linewidths=0.2)
    pc.set_clim(0, vmax)
    ax.add_collection(pc)
    ax.set_xlim(0, 90)
    ax.set_ylim(-180, 180)
    ax.set_yticks([-180, -135, -90, -45, 0, 45, 90, 135, 180])
    ax.set_yticklabels(["-180\ninner", "-135", "-90\nside -y", "-45", "0\nouter", "45",
                        "90\nside +y", "135", "180\ninner"])
    ax.set_xticks(range(0, 91, 15))
    ax.set_xlabel("bend angle theta [deg] (0 = bend inlet, 90 = bend outlet)")
    ax.set_ylabel("circumferential angle phi [deg]")
    ax.plot(r["peakTheta"], r["peakPhi"], "c+", ms=12, mew=2)
    ax.set_title("unrolled elbow wall (+ = peak)")

    ax3 = fig.add_subplot(gs[0, 1], projection="3d")
    verts = [points[f] for f in faces]
    colors = cmap(np.clip(val / vmax, 0, 1))
    p3 = Poly3DCollection(verts, facecolors=colors, edgecolors=(0, 0, 0, 0.15),
                          linewidths=0.2)
    ax3.add_collection3d(p3)
    lo, hi = points[np.unique(np.concatenate(faces))].min(0), \
        points[np.unique(np.concatenate(faces))].max(0)
    c = 0.5 * (lo + hi)
    h = 0.5 * (hi - lo).max()
    ax3.set_xlim(c[0] - h, c[0] + h)
    ax3.set_ylim(c[1] - h, c[1] + h)
    ax3.set_zlim(c[2] - h, c[2] + h)
    ax3.set_xlabel("x [m]")
    ax3.set_ylabel("y [m]")
    ax3.set_zlabel("z [m]")
    ax3.view_init(elev=-40, azim=-25)
    ax3.set_title("3D, seen from below / outside the bend\n(flow in +x, out +z; g = -z)",
                  pad=18)

    cax = fig.add_subplot(gs[0, 2])
    sm = plt.cm.ScalarMappable(cmap=cmap, norm=plt.Normalize(0, vmax))
    fig.colorbar(sm, cax=cax, label="%s eroded mass per area per mass of sand\n[kg/m2 per kg]"
                 % r["label"])
    fig.suptitle("elbowErosion (%s): %s erosion on elbowWall, %s" % (variant, r["label"], window))
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)


def plotAngle(res, avail, theta, phi, path, variant, window):
    nb = 24                                     # = axial cells of the bend
    edges = np.linspace(0, 90, nb + 1)
    mid = 0.5 * (edges[1:] + edges[:-1])
    dth = edges[1] - edges[0]
    idx = np.clip(np.digitize(theta, edges) - 1, 0, nb - 1)
    outer = np.abs(phi) < 90
    fig, axs = plt.subplots(1, 2, figsize=(12, 4.6), sharey=True)
    for j, (key, _, label, _) in enumerate(avail):
        m = res[key]["massFace"]
        col = "C%d" % j
        axs[0].plot(mid, np.bincount(idx, weights=m, minlength=nb) / dth, "-o", ms=3,
                    color=col, label=label)
        axs[1].plot(mid, np.bincount(idx[outer], weights=m[outer], minlength=nb) / dth,
                    "-", color=col, label=label + ", outer half (|phi| < 90)")
        axs[1].plot(mid, np.bincount(idx[~outer], weights=m[~outer], minlength=nb) / dth,
                    "--", color=col, label=label + ", inner half")
    for ax, t in zip(axs, ["whole circumference", "outer / inner half of the pipe"]):
        ax.set_xlabel("bend angle theta [deg] (0 = bend inlet, 90 = bend outlet)")
        ax.set_xticks(range(0, 91, 15))
        ax.set_xlim(0, 90)
        ax.set_yscale("log")
        ax.grid(alpha=0.3, which="both")
        ax.set_title(t)
        ax.legend(fontsize=8)
    axs[0].set_ylabel("eroded mass per degree of bend per mass of sand\n[kg/deg per kg]")
    fig.suptitle("elbowErosion (%s): erosion along the elbow, %s" % (variant, window))
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)


# ------------------------------------------------------------ collect -------
NOTES = {
    "trajectory": "this project's hard-sphere model (pair + wall), own erosion fields",
    "none": "no pair collisions; walls: standardWallInteraction rebound; "
            "stock particleErosion (centre hits)",
    "pairCollision": "stock soft-sphere DEM; shortened (~660 subcycles/step); "
                     "wall contacts are not seen by cloud functions: no erosion",
}


def loadSummaries(cases):
    out = []
    for c in cases:
        p = os.path.join(c, "summary.json")
        if os.path.isfile(p):
            out.append(json.load(open(p)))
        else:
            print("postProcess.py: no %s (run failed?)" % p)
    return out


def mratio(s, key):
    m = s["models"].get(key)
    return m["ratio"] if m else None


def collect(args):
    here = os.getcwd()
    S = loadSummaries(args.cases)
    el = "" if args.elapsed is None else \
        " Whole study: %.0f s wall clock." % args.elapsed
    if args.collect == "compare":
        L = ["# elbowErosion: collision variants compared\n", regenerated(),
             "Same mesh, flow stage (0-%g s, collisionModel none, shared) and sand "
             "injection; eroded mass per mass of sand over the steady window "
             "(summary.md of each run; Finnie volume x 7800 kg/m3). Peak: face of "
             "largest eroded mass per area (Finnie), theta along the bend (0-90 deg).%s\n"
             % (S[0]["SOI"] if S else 0.03, el),
             "| variant | end time [s] | window [s] | sand injected, window / whole run [kg] "
             "| eroded / sand, Finnie [kg/kg] | Oka [kg/kg] | E/CRC [kg/kg] "
             "| peak Finnie [kg/m2 per kg] at theta, wall | DPMFoam sand stage CPU / wall [s] "
             "| sand stage CPU, first 0.02 s of sand [s] (x trajectory) "
             "| flow stage CPU / wall [s] | collisions since SOI (pair / wall) | note |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
        ref = [s.get("cpuFirst") for s in S if s["variant"] == "trajectory"]
        ref = ref[0] if ref and ref[0] else None
        for s in S:
            f = s["models"].get("finnie")
            peak = "-" if not f else "%s at %.0f deg, %s" % (
                fmt(f["peak"]), f["peakTheta"], f["peakSide"].split(" (")[0])
            c = s.get("collisions")
            if c:
                coll = "%d / %d" % (c.get("pair", 0), c.get("wall", 0))
            elif s["variant"] == "none":
                coll = "0 / (rebounds not counted)"
            else:
                coll = "not reported"
            win = "%g-%g" % (s["t0"], s["endTime"]) if s["window"].startswith("steady") else \
                "%g-%g (whole run)" % (s["t0"], s["endTime"])
            first = s.get("cpuFirst")
            firstCol = "-" if first is None else "%s (%.2fx)" % (fmt(first, 4), first / ref) \
                if ref else fmt(first, 4)
            L.append("| %s | %g | %s | %s / %s | %s | %s | %s | %s | %s / %s | %s | %s / %s | %s | %s |"
                     % (s["variant"], s["endTime"], win, fmt(s["sandWindow"]),
                        fmt(s["sandInjected"]), fmt(mratio(s, "finnie")),
                        fmt(mratio(s, "oka")), fmt(mratio(s, "ecrc")), peak,
                        fmt(s["cpu"], 4), fmt(s["clock"], 4), firstCol,
                        fmt(s["cpuFlow"], 4), fmt(s["clockFlow"], 4), coll,
                        NOTES.get(s["variant"], "")))
        L.append("")
        open(os.path.join(here, "comparison.md"), "w").write("\n".join(L))
        print("\n".join(L))
        return
    if args.collect == "parcels":
        return collectParcels(S, here, el)
    # massLoading
    rows = sorted(S, key=lambda s: (s["variant"], s["loading"]))
    L = ["# elbowErosion: mass-loading study\n", regenerated(),
         "Sand injection rate scaled (parcels per second); end time %s s, eroded mass "
         "per mass of sand (Finnie, x 7800 kg/m3) over the steady window. 'on': "
         "trajectory (particle-particle and particle-wall collisions); 'off': "
         "collisionModel none (wall rebound by standardWallInteraction, stock "
         "particleErosion, centre hits).%s\n"
         % (", ".join(sorted(set("%g" % s["endTime"] for s in S))), el),
         "| collisions | parcels/s | mass loading [%] | window [s] | sand in window [kg] "
         "| eroded / sand, Finnie [kg/kg] | Oka [kg/kg] | E/CRC [kg/kg] | pair collisions "
         "/ wall collisions since SOI (elbowWall impacts in the window) "
         "| DPMFoam sand stage CPU / wall [s] |",
         "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for s in rows:
        c = s.get("collisions")
        L.append("| %s | %g | %.2f | %g-%g | %s | %s | %s | %s | %s | %s / %s |"
                 % ("on (trajectory)" if s["variant"] == "trajectory" else "off (none)",
                    s["parcelsPerSecond"], 100 * s["loading"], s["t0"], s["endTime"],
                    fmt(s["sandWindow"]), fmt(mratio(s, "finnie")), fmt(mratio(s, "oka")),
                    fmt(mratio(s, "ecrc")),
                    "%d / %d (%d)" % (c["pair"], c["wall"], s["impactsWindow"]) if c else "-",
                    fmt(s["cpu"], 4), fmt(s["clock"], 4)))
    if S:
        L.append("\nFlow stage (shared, 0-%g s): CPU %s s, wall %s s.\n"
                 % (S[0]["SOI"], fmt(S[0]["cpuFlow"], 4), fmt(S[0]["clockFlow"], 4)))
    open(os.path.join(here, "massLoading.md"), "w").write("\n".join(L))
    print("\n".join(L))

    fig, (ax, axr) = plt.subplots(1, 2, figsize=(12, 4.6))
    for v, lab, mk in [("trajectory", "collisions on (trajectory)", "o-"),
                       ("none", "collisions off (none: walls only)", "s--")]:
        rr = [s for s in rows if s["variant"] == v and mratio(s, "finnie") is not None]
        keys = [("finnie", "Finnie", mk)]
        if v == "trajectory":
            keys += [("oka", "Oka", "^:"), ("ecrc", "E/CRC", "v:")]
        for key, lab2, m2 in keys:
            r2 = [s for s in rr if mratio(s, key) is not None]
            if not r2:
                continue
            x = [100 * s["loading"] for s in r2]
            y = [mratio(s, key) for s in r2]
            ax.plot(x, y, m2, label="%s, %s" % (lab, lab2))
            axr.plot(x, [yi / y[0] for yi in y], m2, label="%s, %s" % (lab, lab2))
    ax.set_yscale("log")
    ax.set_ylabel("eroded mass per mass of sand [kg/kg]")
    ax.set_title("erosion ratio on elbowWall")
    axr.set_ylabel("erosion ratio / erosion ratio at the lowest loading [-]")
    axr.set_title("relative to the lowest loading")
    axr.axhline(1.0, color="k", lw=0.5)
    for a_ in (ax, axr):
        a_.set_xscale("log")
        a_.set_xlabel("mass loading, sand / air mass flow rate [%]")
        a_.grid(alpha=0.3, which="both")
        a_.legend(fontsize=8)
    fig.suptitle("elbowErosion: erosion per mass of sand vs mass loading")
    fig.savefig(os.path.join(here, "massLoading.png"), dpi=110, bbox_inches="tight")
    plt.close(fig)

def collectParcels(S, here, el):
    """Allrun -parcelStudy: parcels of N particles, and more sand."""
    L = ["# elbowErosion: parcels of N particles\n", regenerated(),
         "trajectory model, `parcels equivalentVolume; scaleRestitution true;` (defaults); "
         "parcels per second = 50000 x sand / N; eroded mass per mass of sand over the "
         "steady window; peak: face of largest eroded mass per area (Finnie, kg/m2 per kg of "
         "sand) at theta along the bend, phi around the pipe (0 = outer wall). Noise: the "
         "window cut in two halves, Finnie peak of each half (spread |p1 - p2|/mean) and "
         "RMS(half 1 - half 2)/RMS(window) over the faces of elbowWall.%s\n" % el,
         "| particles per parcel N | sand x | parcels injected | particles injected | mass loading [%] "
         "| eroded / sand, Finnie [kg/kg] | Oka [kg/kg] | E/CRC [kg/kg] "
         "| peak Finnie [kg/m2 per kg] at theta, phi | Oka peak at theta | E/CRC peak at theta "
         "| halves: peaks, spread | map noise | pair / wall collisions since SOI "
         "| elbowWall impacts (window) | DPMFoam sand stage CPU / wall [s] | model's own CPU [s] "
         "| p solver | time steps | p iterations per step |",
         "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    base = None
    for s in S:
        n = s.get("nParticle", 1)
        if base is None:
            base = s
        sand = s["sandRate"] / base["sandRate"] if base["sandRate"] else float("nan")
        f = s["models"].get("finnie")
        o = s["models"].get("oka")
        e = s["models"].get("ecrc")
        h = s.get("halves") or {}
        c = s.get("collisions") or {}
        L.append("| %g | %.3g | %s | %s | %.2f | %s | %s | %s | %s at %.0f, %.0f deg | %.0f deg | %.0f deg "
                 "| %s / %s, %.0f %% | %.2f | %d / %d | %s | %s / %s | %s | %s | %s | %s |"
                 % (n, sand, s["parcelsInjected"], fmt(n * (s["parcelsInjected"] or 0)),
                    100 * s["loading"], fmt(mratio(s, "finnie")), fmt(mratio(s, "oka")),
                    fmt(mratio(s, "ecrc")), fmt(f["peak"]), f["peakTheta"], f["peakPhi"],
                    o["peakTheta"], e["peakTheta"],
                    fmt(h.get("peak1")), fmt(h.get("peak2")), 100 * h.get("peakSpread", float("nan")),
                    h.get("mapNoise", float("nan")), c.get("pair", 0), c.get("wall", 0),
                    fmt(s["impactsWindow"]), fmt(s["cpu"], 4), fmt(s["clock"], 4),
                    fmt(c.get("modelCpu"), 3), s.get("pSolver", "-"), s.get("steps", "-"),
                    "%.1f" % (s["pIterations"] / s["steps"]) if s.get("steps") else "-"))
    if S:
        L.append("\nFlow stage (shared, 0-%g s): CPU %s s, wall %s s.\n"
                 % (S[0]["SOI"], fmt(S[0]["cpuFlow"], 4), fmt(S[0]["clockFlow"], 4)))
    open(os.path.join(here, "parcels.md"), "w").write("\n".join(L))
    print("\n".join(L))


if __name__ == "__main__":
    main()
