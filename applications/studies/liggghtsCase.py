"""A box scene run with LIGGGHTS (the DEM engine of CFDEMcoupling), for the
error-against-run-time study (errorVsRuntime.py).

The case is written from the study's own scene (the same positions,
velocities, spins, diameters and densities as every other variant):

  data.scene   LIGGGHTS data file (atom_style granular): Atoms
               "id type diameter density x y z", Velocities
               "id vx vy vz omegax omegay omegaz"; particles are type 1
  in.scene     the input script: units si, boundary f f f, Hertz-Mindlin
               (pair_style gran model hertz tangential history) with
               youngsModulus E, poissonsRatio, coefficientRestitution and
               coefficientFriction per type pair (type 1-1: the scene's pair
               e and mu; type 1-2: the walls' e and mu), the six box planes
               as mesh-free walls (fix wall/gran ... primitive type 2
               xplane/yplane/zplane), gravity (fix gravity, the acceleration
               the study gives the reference: g (1 - rho_f/rho_p)),
               fix nve/sphere, and a dump of every sphere at each output time.

Run serially (`liggghts -in in.scene -log log.liggghts -screen none`);
run time is the process CPU time of the liggghts process (user + system,
from the operating system: start-up and dump output included, as the
OpenFOAM solver's ExecutionTime includes its own), and LIGGGHTS' "Loop time"
is kept beside it.

LIGGGHTS computes the normal damping of Hertz from coefficientRestitution
(beta = ln e / sqrt(ln^2 e + pi^2), gamma_n = -2 sqrt(5/6) beta
sqrt(S_n m*)); headOnRestitution() measures the e it actually gives.
"""

import math
import os
import re
import subprocess

LIGGGHTS = "liggghts"


def shear_modulus(E, nu):
    return E / (2 * (1 + nu))


def rayleigh_time(E, nu, rho, r):
    """Rayleigh time of a sphere: pi r sqrt(rho/G) / (0.1631 nu + 0.8766)."""
    return math.pi * r * math.sqrt(rho / shear_modulus(E, nu)) / (0.1631 * nu + 0.8766)


def hertz_contact_time(E, nu, rho, r, v):
    """Duration of an elastic Hertz impact of two equal spheres at closing
    speed v: 2.87 (m*^2 / (R* Y*^2 v))^(1/5)."""
    m = rho * math.pi * 4 / 3 * r ** 3
    mStar, rStar = m / 2, r / 2
    yStar = E / (2 * (1 - nu * nu))
    return 2.87 * (mStar ** 2 / (rStar * yStar ** 2 * v)) ** 0.2


def installed():
    try:
        subprocess.run([LIGGGHTS, "-h"], stdin=subprocess.DEVNULL, capture_output=True, timeout=60)
        return True
    except (OSError, subprocess.TimeoutExpired):
        return False


def write_data(path, spheres, size, lower=(0.0, 0.0, 0.0), title="scene"):
    """spheres: objects with x, U, omega, d, rho (tuples/floats)."""
    lines = ["LIGGGHTS data file: %s, written by applications/studies/liggghtsCase.py" % title, "",
             "%d atoms" % len(spheres), "2 atom types", ""]
    for k, ax in enumerate("xyz"):
        lines.append("%r %r %slo %shi" % (float(lower[k]), float(size[k]), ax, ax))
    lines += ["", "Atoms", ""]
    for i, p in enumerate(spheres):
        lines.append("%d 1 %r %r %r %r %r" % ((i + 1, float(p.d), float(p.rho)) + tuple(map(float, p.x))))
    lines += ["", "Velocities", ""]
    for i, p in enumerate(spheres):
        lines.append("%d %r %r %r %r %r %r" % ((i + 1,) + tuple(map(float, p.U)) + tuple(map(float, p.omega))))
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def write_input(path, E, nu, e, mu, wallE, wallMu, g, dt, steps, dumpEvery, size,
                lower=(0.0, 0.0, 0.0), skin=1e-4, walls=True):
    """The input script; walls at the box planes unless walls is False or a
    list of (axis, coordinate) planes."""
    planes = [(ax, c) for k, ax in enumerate("xyz") for c in (lower[k], size[k])] if walls is True \
        else (walls or [])
    gmag = math.sqrt(sum(c * c for c in g))
    lines = [
        "# LIGGGHTS input written by applications/studies/liggghtsCase.py",
        "# Hertz-Mindlin, E = %g Pa, nu = %g, e = %g (walls %g), mu = %g (walls %g), dt = %.6g s" % (
            E, nu, e, wallE, mu, wallMu, dt),
        "atom_style      granular",
        "atom_modify     map array",
        "boundary        f f f",
        "newton          off",
        "communicate     single vel yes",
        "units           si",
        "processors      1 1 1",
        "read_data       data.scene",
        "neighbor        %r bin" % skin,
        "neigh_modify    delay 0",
        "",
        "# particles: type 1; walls: type 2",
        "fix m1 all property/global youngsModulus peratomtype %r %r" % (E, E),
        "fix m2 all property/global poissonsRatio peratomtype %r %r" % (nu, nu),
        "fix m3 all property/global coefficientRestitution peratomtypepair 2 %r %r %r %r" % (
            e, wallE, wallE, wallE),
        "fix m4 all property/global coefficientFriction peratomtypepair 2 %r %r %r %r" % (
            mu, wallMu, wallMu, wallMu),
        "pair_style      gran model hertz tangential history",
        "pair_coeff      * *",
        "timestep        %r" % dt,
        "",
    ]
    for i, (ax, c) in enumerate(planes):
        lines.append("fix wall%d all wall/gran model hertz tangential history primitive type 2 %splane %r" % (
            i, ax, float(c)))
    if gmag > 0:
        lines.append("fix gravi all gravity %r vector %r %r %r" % ((gmag,) + tuple(c / gmag for c in g)))
    lines += [
        "fix integr all nve/sphere",
        "thermo_style    custom step atoms ke cpu",
        "thermo          %d" % dumpEvery,
        "dump            dmp all custom %d dump.scene id x y z vx vy vz omegax omegay omegaz radius" % dumpEvery,
        "dump_modify     dmp sort id format \"%d" + " %.17g" * 10 + "\"",
        "run             %d" % steps,
    ]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def run(path):
    """Runs in.scene in path; returns the process CPU time (user + sys) and
    the log's Loop time, both in s."""
    with open(os.path.join(path, "stdout.liggghts"), "w") as out:
        proc = subprocess.Popen([LIGGGHTS, "-in", "in.scene", "-log", "log.liggghts", "-nocite",
                                 "-screen", "none"], cwd=path, stdout=out, stderr=subprocess.STDOUT,
                                stdin=subprocess.DEVNULL)
        _, status, usage = os.wait4(proc.pid, 0)
    proc.returncode = os.waitstatus_to_exitcode(status)
    with open(os.path.join(path, "log.liggghts")) as f:
        log = f.read()
    if proc.returncode != 0 or "ERROR" in log:
        err = [l for l in log.splitlines() if "ERROR" in l]
        raise RuntimeError("liggghts failed in %s: %s" % (path, err[-1] if err else "exit %d" % proc.returncode))
    m = re.findall(r"^Loop time of (\S+) on 1 procs for (\d+) steps with (\d+) atoms", log, re.M)
    if not m:
        raise RuntimeError("no Loop time in %s/log.liggghts" % path)
    if int(m[-1][2]) != int(re.search(r"^\s*(\d+) atoms", open(os.path.join(path, "data.scene")).read(), re.M).group(1)):
        raise RuntimeError("liggghts lost atoms in %s (%s left)" % (path, m[-1][2]))
    return usage.ru_utime + usage.ru_stime, float(m[-1][0]), log


def read_dump(path, dt):
    """{time: (ids, x (N,3), U (N,3), omega (N,3), radius)} of dump.scene,
    time = step dt."""
    out = {}
    with open(os.path.join(path, "dump.scene")) as f:
        lines = f.read().splitlines()
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1])
            n = int(lines[i + 3])
            cols = lines[i + 8].split()[2:]
            rows = [list(map(float, l.split())) for l in lines[i + 9:i + 9 + n]]
            rows.sort(key=lambda r: r[0])
            c = {name: k for k, name in enumerate(cols)}
            out[step * dt] = {
                "id": [int(r[c["id"]]) for r in rows],
                "x": [(r[c["x"]], r[c["y"]], r[c["z"]]) for r in rows],
                "U": [(r[c["vx"]], r[c["vy"]], r[c["vz"]]) for r in rows],
                "omega": [(r[c["omegax"]], r[c["omegay"]], r[c["omegaz"]]) for r in rows],
            }
            i += 9 + n
        else:
            i += 1
    return out


class _Sphere:
    def __init__(self, x, U, d, rho):
        self.x, self.U, self.omega, self.d, self.rho = x, U, (0.0, 0.0, 0.0), d, rho


def head_on_restitution(path, E, nu, e, wallE, d, rho, v=1.0):
    """Restitution LIGGGHTS gives with this set-up: a head-on pair at closing
    speed v and a normal impact at v/2 on the wall x = Lx (no gravity, no
    friction), dt = T_R/20. Returns (e_pair, e_wall, contact time of the pair
    by Hertz, Rayleigh time)."""
    os.makedirs(path, exist_ok=True)
    L = (6 * d, 6 * d, 4 * d)
    spheres = [_Sphere((2 * d, 1.5 * d, 2 * d), (v / 2, 0, 0), d, rho),
               _Sphere((3.5 * d, 1.5 * d, 2 * d), (-v / 2, 0, 0), d, rho),
               _Sphere((5.2 * d, 4.5 * d, 2 * d), (v / 2, 0, 0), d, rho)]
    write_data(os.path.join(path, "data.scene"), spheres, L, title="head-on restitution check")
    tR = rayleigh_time(E, nu, rho, d / 2)
    dt = tR / 20
    steps = int(math.ceil(2.5 * d / (v / 2) / dt))     # all three have separated by then
    write_input(os.path.join(path, "in.scene"), E, nu, e, 0.0, wallE, 0.0, (0, 0, 0), dt, steps, steps, L,
                walls=[("x", L[0])])
    run(path)
    end = read_dump(path, dt)
    last = end[max(end)]["U"]
    return (-(last[0][0] - last[1][0]) / v, -last[2][0] / (v / 2),
            hertz_contact_time(E, nu, rho, d / 2, v), tR)
