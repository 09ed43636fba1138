"""Decomposed runs give the serial answer; cyclic boundaries; restart; the
reordering of the cloud by cell (sortInterval) leaves the answer alone.

Parallel runs use mpirun --oversubscribe (more ranks than the 2 cores of
the test machine) and 'simple' slabs along x, so that the scenes below put
pairs, a Newton's cradle and wall impacts right on processor boundaries.
"""

import math
import os
import random
import re
import sys
import subprocess
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "applications", "scripts"))

from trajectoryCase import BoxCase, Parcel, time_name  # noqa: E402
from collisionsDat import read_collisions  # noqa: E402

WORK = os.environ.get("TC_TEST_WORK", os.path.join(tempfile.gettempdir(), "trajectoryCollisionTests"))
R = 0.001


def dist(a, b):
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))


def kinetic(parcels):
    return sum(0.5 * p.mass * sum(u * u for u in p.U) for p in parcels)


def boundaryScene():
    """Pairs, a cradle and wall impacts on the slab boundaries x = 0.025,
    0.05, 0.075 of a 0.1 m box, contacts at distinct times in the step."""
    dt, v = 1e-4, 1.0
    ps = []
    for k, xb in enumerate((0.025, 0.05, 0.075)):
        y = 0.02 + 0.02 * k
        gap = 2 * v * (0.2 + 0.2 * k) * dt
        ps.append(Parcel((xb - R - gap / 2, y, 0.05), (v, 0.05, 0), omega=(0, 0, 100), d=2 * R))
        ps.append(Parcel((xb + R + gap / 2, y + 0.3 * R, 0.05), (-v, 0, 0.1), d=2 * R))
    # Newton's cradle across x = 0.05
    ps.append(Parcel((0.05 - 5 * R - 0.3 * v * dt, 0.08, 0.05), (v, 0, 0), d=2 * R))
    for k in range(4):
        ps.append(Parcel((0.05 - 3 * R + 2 * R * k, 0.08, 0.05), (0, 0, 0), d=2 * R))
    # wall impacts on the floor next to the boundaries, at angles
    for k, xb in enumerate((0.025, 0.05, 0.075)):
        for side in (-1, 1):
            ps.append(Parcel((xb + side * 0.4 * R, 0.09, R + 0.5 * v * dt * (0.5 + 0.1 * k)),
                             (-side * 0.7 * v, 0, -v), d=2 * R))
    return ps, dt


def randomGas(seed, L, speed, spin=None, n=200):
    """n spheres of radius R at random in a box of L, 0.2 R apart at least,
    each velocity component normal of deviation speed (and, with spin, each
    spin component of deviation spin)."""
    rnd = random.Random(seed)
    parcels = []
    while len(parcels) < n:
        x = tuple(rnd.uniform(2 * R, L - 2 * R) for _ in range(3))
        if all(dist(x, p.x) > 2.2 * R for p in parcels):
            U = tuple(rnd.gauss(0, speed) for _ in range(3))
            omega = (0, 0, 0) if spin is None else tuple(rnd.gauss(0, spin) for _ in range(3))
            parcels.append(Parcel(x, U, omega=omega, d=2 * R))
    return parcels


class ParallelSerial(unittest.TestCase):
    coeffs = {"e": 0.9, "mu": 0.3, "walls": {"walls": {"e": 0.8, "mu": 0.2}}}

    def compare(self, a, b, tol):
        self.assertEqual(len(a), len(b))
        worst = 0.0
        for p, q in zip(a, b):
            self.assertEqual((p.origProc, p.origId), (q.origProc, q.origId))
            worst = max(worst, dist(p.x, q.x) / R, dist(p.U, q.U), R * dist(p.omega, q.omega))
        self.assertLess(worst, tol)
        return worst

    def againstSerial(self, name, parcels, tol=1e-10, **kw):
        """The scene run serially and on 2 and 4 ranks, whose states at
        every written time must be the serial ones (tol). Returns the
        serial states and the decomposed cases."""
        kw.setdefault("coeffs", self.coeffs)
        serial = BoxCase(os.path.join(WORK, "Parallel_%s1" % name), cells=(20, 20, 20),
                         **kw).run(parcels)
        cases = []
        for n in (2, 4):
            case = BoxCase(os.path.join(WORK, "Parallel_%s%d" % (name, n)), cells=(20, 20, 20),
                           **kw)
            par = case.run(parcels, nProcs=n)
            for t in sorted(serial):
                self.compare(serial[t], par[t], tol)
            cases.append(case)
        return serial, cases

    def test_boundaryScene(self):
        parcels, dt = boundaryScene()
        serial, _ = self.againstSerial("boundary", parcels, deltaT=dt, endTime=3 * dt)
        # the collisions happened: the cradle's last sphere (e = 0.9: no
        # unique answer for a touching chain, only serial = parallel) moves
        self.assertGreater(serial[dt][10].U[0], 0.5)
        self.assertLess(serial[dt][0].U[0], 0)

    def test_pushAcrossTheBoundaryBeyondTheHalo(self):
        """A sphere sped up across the slab boundary x = 0.05 within its
        first step: a heavier sphere A (radius 1.52 R, path u = 2 R in the
        step, the longest) hits a resting D (R) at 0.005 dt; D, now at
        1.48 times A's speed, crosses the boundary and meets E (R), which
        comes towards it at 0.7 times A's speed from the next rank, at
        0.985 dt. No pair is within reach as the halo counts it at the
        step's start (radii plus 1.5 times each one's start path, at least
        0.7 times the longest path: D and E 6.28 R apart, reach 6.2 R), so
        neither rank holds a copy of the other's spheres, and no sphere
        goes further than the halo allows any (1.5 u). Only the check of
        the sped-up spheres (D went 1.48 u, beyond its 1.05 u) finds the
        pair: the step is resolved replicated, and gives the serial
        answer."""
        dt = 1e-4
        u = 2 * R
        xD = 0.05 - 1.5 * R
        parcels = [Parcel((xD - 2.53 * R, 0.05, 0.05), (u / dt, 0, 0), d=3.04 * R),
                   Parcel((xD, 0.05, 0.05), (0, 0, 0), d=2 * R),
                   Parcel((xD + 6.28 * R, 0.05, 0.05), (-0.7 * u / dt, 0, 0), d=2 * R)]
        serial, cases = self.againstSerial("push", parcels, deltaT=dt, endTime=2 * dt)
        # D and E met in the first step: E turned back
        self.assertGreater(serial[dt][2].U[0], 0)
        for case in cases:
            first = re.search(r"trajectory: .*", case.log).group(0)
            self.assertIn("replicated 1, copies 0,", first)

    def test_erosionAcrossBoundaries(self):
        """Floor impacts right at the slab boundaries, each on a face of the
        rank next to the parcel's (the centre crosses the boundary in the
        step before the impact), with the three erosion models: the impact and erosion fields of 2 and 4
        ranks are the serial ones face by face (1e-12 of the largest), the
        decomposed steps resolved by the halo."""
        from trajectoryCase import read_patch_values
        dt, v = 1e-4, 1.0
        parcels = []
        for k, xb in enumerate((0.025, 0.05, 0.075)):
            for side in (-1, 1):
                for j in range(3):
                    # the floor reached at 0.4..0.7 of the step, after the
                    # centre crossed x = xb: the face hit is the other rank's
                    parcels.append(Parcel((xb + side * 0.01 * R,
                                           0.015 + 0.025 * j + 0.008 * k + (0.004 if side > 0 else 0),
                                           R + v * dt * (0.4 + 0.1 * k + 0.05 * j)),
                                          (-side * 0.7 * v, 0.1 * j, -v), d=2 * R))
        coeffs = dict(self.coeffs, erosion={"patches": ["walls"],
                                            "models": ["finnie", "oka", "ecrc"]})
        names = ["kinematicCloud" + f for f in ("Impacts", "ErosionFinnie", "ErosionOka",
                                               "ErosionECRC")]
        fields = {}
        for n in (1, 2, 4):
            case = BoxCase(os.path.join(WORK, "Parallel_erosion%d" % n), deltaT=dt, endTime=3 * dt,
                           cells=(20, 20, 20), coeffs=coeffs)
            case.run(parcels, nProcs=n)
            fields[n] = {f: read_patch_values(case.path, 3 * dt, f, "walls") for f in names}
            if n > 1:
                self.assertEqual(case.log.count(", replicated 1,"), 0)
                self.assertGreater(case.log.count(", replicated 0,"), 0)
        self.assertEqual(sum(fields[1][names[0]]), len(parcels))   # every one hit the floor
        for n in (2, 4):
            for f in names:
                scale = max(abs(v) for v in fields[1][f])
                self.assertGreater(scale, 0, f)
                worst = max(abs(a - b) for a, b in zip(fields[1][f], fields[n][f]))
                self.assertLessEqual(worst, 1e-12 * scale, "%s on %d ranks" % (f, n))

    def test_liquidGas(self):
        """200 glass spheres of 1 mm in water (sphereDrag + gravity,
        dt/tau = 0.07), thrown about in a box of 2 cm cut into 2 and 4
        slabs: the drag paths, their contacts, the handover of the parcels
        the model moves and the tracker's walk across processor faces give
        every decomposition the serial states over 5 steps, to 1e-8 (of
        R, in m/s and in R times rad/s). The gas is chaotic: the
        decompositions' tracking differs by round-off (4e-13 after two
        steps), which its collisions amplify tenfold every two steps, to a
        different collision after ten. Resting contacts
        off (restingSpeed 0): at this step their automatic speed, 2 |a| dt,
        is 0.12 m/s, and resting networks are not yet solved independently
        of the decomposition (issue of dense beds)."""
        L = 0.02
        parcels = randomGas(29, L, 0.2)
        coeffs = dict(self.coeffs, restingSpeed=0)
        serial, cases = self.againstSerial(
            "liquid", parcels, tol=1e-8, size=(L, L, L), deltaT=1e-2, endTime=0.05, writeInterval=1,
            g=(0, 0, -9.81), forces=["sphereDrag", "gravity"], rhoInf=1000.0, nu=1e-6,
            coeffs=coeffs)
        rows = read_collisions(cases[0])
        pairs = sum(r["pair"] for r in rows)
        self.assertGreater(pairs, 20)
        print("RESULT parallel_liquid pair_collisions=%d" % pairs)

    def test_gas2000(self):
        """2000 spheres, 0.1 s: collision count and kinetic-energy history
        of 2 ranks within 1% of serial."""
        rnd = random.Random(17)
        L = 0.06
        parcels = []
        n = 13   # jittered lattice, 13^3 = 2197 sites
        h = L / n
        for i in range(n):
            for j in range(n):
                for k in range(n):
                    if len(parcels) == 2000:
                        break
                    x = ((i + 0.5) * h + rnd.uniform(-0.2, 0.2) * h,
                         (j + 0.5) * h + rnd.uniform(-0.2, 0.2) * h,
                         (k + 0.5) * h + rnd.uniform(-0.2, 0.2) * h)
                    parcels.append(Parcel(x, tuple(rnd.gauss(0, 0.5) for _ in range(3)), d=2 * R))
        cases = {}
        for nProcs in (1, 2):
            case = BoxCase(os.path.join(WORK, "Parallel_gas%d" % nProcs), size=(L, L, L),
                           cells=(12, 12, 12), deltaT=2e-4, endTime=0.1, writeInterval=50,
                           coeffs=self.coeffs)
            states = case.run(parcels, nProcs=nProcs)
            rows = read_collisions(case)
            cases[nProcs] = (states, rows)
        (s1, r1), (s2, r2) = cases[1], cases[2]
        total1 = r1[-1]["sumPair"] + r1[-1]["sumWall"]
        total2 = r2[-1]["sumPair"] + r2[-1]["sumWall"]
        self.assertGreater(total1, 1000)
        self.assertLess(abs(total2 - total1) / total1, 0.01)
        for t in sorted(s1):
            E1, E2 = kinetic(s1[t]), kinetic(s2[t])
            self.assertLess(abs(E2 - E1) / E1, 0.01, t)
        print("RESULT parallel_gas2000 collisions_serial=%d collisions_2ranks=%d" % (total1, total2))


class Cyclic(unittest.TestCase):
    """A pair across a cyclic boundary collides, in serial and parallel."""

    def test_acrossCyclic(self):
        L, dt, v, e = 0.05, 1e-4, 1.0, 0.7
        gap = 2 * v * 0.3 * dt
        parcels = [Parcel((L - R - gap / 2, 0.02, 0.02), (v, 0, 0), d=2 * R),
                   Parcel((R + gap / 2, 0.02, 0.02), (-v, 0, 0), d=2 * R),
                   Parcel((0.02, L - R - gap / 2, 0.03), (0, v, 0), d=2 * R),
                   Parcel((0.02, R + gap / 2, 0.03), (0, -v, 0), d=2 * R)]
        results = {}
        for n in (1, 2):
            case = BoxCase(os.path.join(WORK, "Cyclic_pair%d" % n), size=(L, L, L),
                           cells=(10, 10, 10), deltaT=dt, endTime=2 * dt, periodic="xyz",
                           coeffs={"e": e, "mu": 0.2})
            results[n] = case.run(parcels, nProcs=n)
            a, b, c, d = results[n][dt]
            self.assertAlmostEqual(a.U[0], -e * v, delta=1e-12)
            self.assertAlmostEqual(b.U[0], e * v, delta=1e-12)
            self.assertAlmostEqual(c.U[1], -e * v, delta=1e-12)
            # the contact put a back by e v (dt - tc) from x = L - R
            self.assertAlmostEqual(a.x[0], L - R - e * v * 0.7 * dt, delta=1e-12)
        for p, q in zip(results[1][2 * dt], results[2][2 * dt]):
            self.assertLess(dist(p.x, q.x), 1e-12)


class Restart(unittest.TestCase):
    """Stopped at t1 and restarted from the written time: at t2 the states
    of an uninterrupted run, in serial and in parallel."""

    def scene(self):
        L = 0.03
        return randomGas(23, L, 0.3, spin=100), L

    def test_restart(self):
        parcels, L = self.scene()
        coeffs = {"e": 0.9, "mu": 0.3, "walls": {"walls": {"e": 0.8, "mu": 0.2}}}
        t1, t2, dt = 0.01, 0.02, 1e-4
        for n in (1, 2):
            kw = dict(size=(L, L, L), cells=(6, 6, 6), deltaT=dt, writeInterval=50, coeffs=coeffs,
                      g=(0, 0, -9.81), forces=["gravity"])
            whole = BoxCase(os.path.join(WORK, "Restart_whole%d" % n), endTime=t2, **kw)
            ref = whole.run(parcels, nProcs=n)[t2]
            parts = BoxCase(os.path.join(WORK, "Restart_parts%d" % n), endTime=t1, **kw)
            parts.run(parcels, nProcs=n)
            restarted = parts.restart(t2, nProcs=n)[t2]
            worst = max(max(dist(p.x, q.x) / R, dist(p.U, q.U), R * dist(p.omega, q.omega))
                        for p, q in zip(ref, restarted))
            self.assertLess(worst, 1e-10, "nProcs %d" % n)
            print("RESULT restart_np%d max_difference=%g" % (n, worst))


def bedScene(kind):
    """Under gravity on the floor of a box of 0.03 m: 'column', 10 spheres
    0.2 R apart above each other, dropped from rest onto the floor; 'pile',
    a 3 x 3 layer on the floor, 2 x 2 and 1 in its hollows (settling from
    the start) and 6 dropped from 10..16 R above it (landing after T/2 =
    0.0305 s), 20 spheres. Off the box's middle x = 0.015 by 0.37 R, so
    that on 2 ranks ('simple' along x) the pile spans the boundary."""
    L, ps = 0.03, []
    x0 = 0.5 * L + 0.37 * R
    if kind == "column":
        for i in range(10):
            ps.append(Parcel((x0, 0.5 * L, R + 2.2 * R * i), (0, 0, 0), d=2 * R))
        return ps, L
    h = math.sqrt(2) * R                    # a layer's rise in its hollows
    for i in range(3):
        for j in range(3):
            ps.append(Parcel((x0 + 2 * R * (i - 1), 0.5 * L + 2 * R * (j - 1), R), (0, 0, 0), d=2 * R))
    for i in range(2):
        for j in range(2):
            ps.append(Parcel((x0 + 2 * R * (i - 0.5), 0.5 * L + 2 * R * (j - 0.5), R + h), (0, 0, 0),
                             d=2 * R))
    ps.append(Parcel((x0, 0.5 * L, R + 2 * h), (0, 0, 0), d=2 * R))
    rnd = random.Random(5)
    while len(ps) < 20:
        x = (x0 + rnd.uniform(-2 * R, 2 * R), 0.5 * L + rnd.uniform(-2 * R, 2 * R),
             rnd.uniform(R + 2 * h + 10 * R, R + 2 * h + 16 * R))
        if all(dist(x, p.x) > 2.2 * R for p in ps):
            ps.append(Parcel(x, (0, 0, 0), d=2 * R))
    return ps, L


def pilesScene(columnStart=1.5):
    """Under gravity on the floor of a 0.06 x 0.02 x 0.02 m box (12 x 4 x 4
    cells): four pyramids of 5 touching spheres (2 x 2 on the floor, one in
    their hollow, settling from the start) at x = 0.12, 0.42, 0.58, 0.88 L,
    each inside one slab of 'simple' decompositions along x on 2, 3 and 4
    ranks; and a sphere rolling on the floor
    (0.3 m/s, rolling spin) from 1.5 R before x = 0.5 L across it (at
    about 5 ms), resting on the floor, its own network, that changes
    processor within the run."""
    L, W = 0.06, 0.02
    ps = []
    h = math.sqrt(2) * R
    for xc in (0.12 * L, 0.42 * L, 0.58 * L, 0.88 * L):
        for i in (-1, 1):
            for j in (-1, 1):
                ps.append(Parcel((xc + i * R, 0.5 * W + j * R, R), (0, 0, 0), d=2 * R))
        ps.append(Parcel((xc, 0.5 * W, R + h), (0, 0, 0), d=2 * R))
    for k in range(2):
        ps.append(Parcel((0.5 * L - columnStart * R, 0.25 * W, R + 2 * R * k), (0.3, 0, 0),
                         omega=(0, (1 - 2 * k) * 0.3 / R, 0), d=2 * R))
    return ps, (L, W, W)


def last(states):
    """The parcels at the last written time (its name may end in round-off
    of the summed steps, e.g. 0.060000000000001)."""
    return states[max(states)]


def worstDifference(a, b):
    """Largest difference of positions (in R), velocities and spins (R w)."""
    assert [(p.origProc, p.origId) for p in a] == [(q.origProc, q.origId) for q in b]
    return max(max(dist(p.x, q.x) / R, dist(p.U, q.U), R * dist(p.omega, q.omega))
               for p, q in zip(a, b))


class BedRestart(unittest.TestCase):
    """A settling column and a small pile: resting contacts carry them at
    the restart (T/2 = 0.0305 s). Restarted from the written time, at T the
    states of the uninterrupted run (1e-10: the restart reads positions,
    velocities, spins at 17 digits and the carried resting impulses, see
    doc/reference.md), serially and on 2 ranks from the processor directories. Without
    the carried impulses (the file removed) the restart differs (> 1e-10):
    the test sees them."""
    coeffs = {"e": 0.5, "mu": 0.3, "walls": {"walls": {"e": 0.5, "mu": 0.3}}}
    # restarted at step 305, not a multiple of sortInterval (10): the
    # cloud is reordered on the same steps as in the uninterrupted run
    t1, t2, dt = 0.0305, 0.061, 1e-4

    def cases(self, kind, n, tag=""):
        if kind == "piles":
            parcels, size = pilesScene()
            cells = (12, 4, 4)
        else:
            parcels, L = bedScene(kind)
            size, cells = (L, L, L), (4, 4, 4)
        kw = dict(size=size, cells=cells, deltaT=self.dt, writeInterval=305,
                  coeffs=self.coeffs, g=(0, 0, -9.81), forces=["gravity"])
        whole = BoxCase(os.path.join(WORK, "BedRestart_%s_whole%d" % (kind, n)), endTime=self.t2, **kw)
        ref = last(whole.run(parcels, nProcs=n))
        parts = BoxCase(os.path.join(WORK, "BedRestart_%s_parts%d%s" % (kind, n, tag)),
                        endTime=self.t1, **kw)
        parts.run(parcels, nProcs=n)
        return ref, parts

    def carriedFiles(self, case, n, t1=None):
        t = time_name(case.path if n == 1 else os.path.join(case.path, "processor0"),
                      self.t1 if t1 is None else t1)
        if n == 1:
            return [os.path.join(case.path, t, "uniform/lagrangian/kinematicCloud/kinematicCloudRestingContacts")]
        return [os.path.join(case.path, "processor%d" % k, t,
                             "uniform/lagrangian/kinematicCloud/kinematicCloudRestingContacts")
                for k in range(n)]

    def check(self, kind, n):
        ref, parts = self.cases(kind, n)
        files = self.carriedFiles(parts, n)
        for f in files:
            self.assertTrue(os.path.isfile(f), f)
        restarted = last(parts.restart(self.t2, nProcs=n))
        m = re.search(r"trajectory restart: (\d+) resting contacts carried", parts.log)
        self.assertIsNotNone(m, "no carried contacts read at the restart")
        carried = int(m.group(1))
        # the column still settling at T/2 (8 of its 10 contacts pressed);
        # the pile at rest: 9 on the floor, 16 of its 2 x 2 on the 3 x 3, 4
        # of the top one
        # (piles: 4 x 8 contacts of the pyramids, 2 of the rolling column)
        self.assertGreaterEqual(carried, {"column": 8, "pile": 29, "piles": 34}[kind])
        worst = worstDifference(ref, restarted)
        self.assertLess(worst, 1e-10, "%s, nProcs %d" % (kind, n))
        print("RESULT bedRestart_%s_np%d carried=%d max_difference=%g" % (kind, n, carried, worst))
        return ref, parts

    def test_column(self):
        ref, _ = self.check("column", 1)
        # at rest on the floor at T: a column of touching spheres, each
        # contact below within the overlap a knock left to the next step may
        # leave (restingOverlap, default 1e-3 R)
        for i, p in enumerate(sorted(ref, key=lambda p: p.x[2])):
            self.assertAlmostEqual(p.x[2], R + 2 * R * i, delta=1e-6 * R + 1e-3 * R * i)
        self.check("column", 2)

    def test_pile(self):
        self.check("pile", 1)
        self.check("pile", 2)

    def test_pilesOnTheirRanks(self):
        """The piles of Decompositions.test_restingNetworksOnTheirRanks on 2
        ranks: their steps go by the halo, each processor keeps (and writes)
        the carried contacts of its own parcels only."""
        ref, parts = self.check("piles", 2)
        steps = re.findall(r"trajectory: [^\n]*", parts.log)
        halo = [l for l in steps if ", replicated 0," in l and re.search(r", resting [1-9]", l)]
        self.assertGreater(len(halo), 0.9 * len(steps))

    def test_writtenAsTheParcelsLeave(self):
        """The rolling column of the piles started 1.45 R before x = L/2:
        on 2 ranks it crosses to the other rank during the tracking of step
        49 (at 4.83 ms), after that step's halo resolution, and the case is
        written at its end and restarted from there. The column's carried
        impulses are written by the rank that resolved it (not the one it
        is on at the write): all 35 contacts are read back, and the
        restart gives the uninterrupted run's states (1e-10)."""
        parcels, size = pilesScene(columnStart=1.45)
        t1, t2 = 0.0049, 0.0098
        kw = dict(size=size, cells=(12, 4, 4), deltaT=self.dt, writeInterval=49,
                  coeffs=self.coeffs, g=(0, 0, -9.81), forces=["gravity"])
        whole = BoxCase(os.path.join(WORK, "BedRestart_leaving_whole"), endTime=t2, **kw)
        wholeStates = whole.run(parcels, nProcs=2)
        ref = last(wholeStates)
        parts = BoxCase(os.path.join(WORK, "BedRestart_leaving_parts"), endTime=t1, **kw)
        before = last(parts.run(parcels, nProcs=2))
        column = before[-2:]
        # at the write, both spheres of the column are past the boundary
        for p in column:
            self.assertGreater(p.x[0], 0.5 * size[0])
        line = re.findall(r"trajectory: [^\n]*", parts.log)[-1]
        self.assertIn(", replicated 0,", line)     # its last step by the halo
        restarted = last(parts.restart(t2, nProcs=2))
        # every contact carried: the pyramids' 4 x 8 and the column's 3 (its
        # pair, and the one or two floor faces at whose edge it rolls at the
        # write: it touches the second or not by round-off; the rank it
        # rolled onto does not hold them, and a cold start of the column
        # would differ by ~1e-11 only, so the count is checked)
        m = re.search(r"trajectory restart: (\d+) resting contacts carried", parts.log)
        self.assertIsNotNone(m, "no carried contacts read at the restart")
        self.assertIn(int(m.group(1)), (34, 35))
        worst = worstDifference(ref, restarted)
        self.assertLess(worst, 1e-10)
        print("RESULT bedRestart_leaving carried=%s max_difference=%g" % (m.group(1), worst))

    def test_binaryWrite(self):
        """The pile written with writeFormat binary (as the stock DPMFoam
        tutorials write) and restarted: the resting contacts' file is
        written in ASCII whatever the case's format (a dictionary's lists in
        binary cannot be read back), every contact is read and the restart
        gives the uninterrupted run's states (1e-10)."""
        parcels, L = bedScene("pile")
        kw = dict(size=(L, L, L), cells=(4, 4, 4), deltaT=self.dt, writeInterval=305,
                  coeffs=self.coeffs, g=(0, 0, -9.81), forces=["gravity"])
        whole = BoxCase(os.path.join(WORK, "BedRestart_binary_whole"), endTime=self.t2, **kw)
        ref = last(whole.run(parcels))
        parts = BoxCase(os.path.join(WORK, "BedRestart_binary_parts"), endTime=self.t1, **kw)
        parts.write(parcels)
        control = os.path.join(parts.path, "system", "controlDict")
        text = open(control).read()
        self.assertIn("writeFormat     ascii;", text)
        open(control, "w").write(text.replace("writeFormat     ascii;", "writeFormat     binary;"))
        parts.prepare()
        parts.solve()
        [carried] = self.carriedFiles(parts, 1)
        with open(carried, errors="replace") as f:
            self.assertIn("format      ascii;", f.read())
        restarted = last(parts.restart(self.t2))
        m = re.search(r"trajectory restart: (\d+) resting contacts carried", parts.log)
        self.assertIsNotNone(m, "no carried contacts read at the restart")
        self.assertGreaterEqual(int(m.group(1)), 29)
        worst = worstDifference(ref, restarted)
        self.assertLess(worst, 1e-10)
        print("RESULT bedRestart_binary carried=%s max_difference=%g" % (m.group(1), worst))

    def test_reconstructedTime(self):
        """The piles run on 2 ranks, written at step 305 and reconstructed
        (reconstructPar keeps processor0's resting contacts only), then
        applications/scripts/reconstructRestingContacts.py gathers every
        processor's into the reconstructed time, and the case restarts
        serially: the uninterrupted 2-rank run's states (5e-8: the round-off
        of the other mesh's positions, amplified by the settling piles over
        305 steps, as in test_serialTimeOnRanks; measured 8.3e-9), every
        contact read (35). With processor0's contacts alone, 16 are read
        and the states differ by 1.8e-6: the test sees the gathering."""
        parcels, size = pilesScene()
        kw = dict(size=size, cells=(12, 4, 4), deltaT=self.dt, writeInterval=305,
                  coeffs=self.coeffs, g=(0, 0, -9.81), forces=["gravity"])
        whole = BoxCase(os.path.join(WORK, "BedRestart_reconstructed_whole"), endTime=self.t2, **kw)
        ref = last(whole.run(parcels, nProcs=2))
        tool = os.path.join(HERE, "..", "..", "applications", "scripts",
                            "reconstructRestingContacts.py")
        results = {}
        for gathered in (True, False):
            parts = BoxCase(os.path.join(WORK, "BedRestart_reconstructed_%s" % gathered),
                            endTime=self.t1, **kw)
            parts.run(parcels, nProcs=2)
            written = sum(len(re.findall(r"\(\d+ \d+ -?\d+ -?\d+ -?\d+ \d+\)", open(f).read()))
                          for f in self.carriedFiles(parts, 2))
            # what reconstructPar left: processor0's contacts
            [kept] = self.carriedFiles(parts, 1)
            processor0 = open(kept).read()
            run = subprocess.run([sys.executable, tool, "-case", parts.path, "-latestTime"],
                                 capture_output=True, text=True)
            self.assertEqual(run.returncode, 0, run.stderr)
            if not gathered:
                with open(kept, "w") as f:      # the collision records only
                    f.write(processor0)
            restarted = last(parts.restart(self.t2))
            m = re.search(r"trajectory restart: (\d+) resting contacts carried", parts.log)
            read = int(m.group(1)) if m else 0
            results[gathered] = (read, worstDifference(ref, restarted), written)
        print("RESULT bedRestart_reconstructed written=%d read=%d difference=%g; "
              "processor0 only: read=%d difference=%g" % (
                  results[True][2], results[True][0], results[True][1],
                  results[False][0], results[False][1]))
        self.assertEqual(results[True][0], results[True][2])
        self.assertLess(results[True][1], 5e-8)
        self.assertLess(results[False][0], results[True][0])
        self.assertGreater(results[False][1], 10 * results[True][1])

    def test_serialTimeOnRanks(self):
        """The piles written by a serial run at step 49 (the pyramids still
        settling), that time decomposed (decomposePar gives every processor
        the time's file of 35 contacts) and restarted on 2 and 3 slabs for
        49 steps. Before the first step the contacts go to the processors
        of their parcels through directories (trajectoryRestart.H): each
        holds its own parcels' only (at most 19 of 35: the two pyramids of
        a half, 8 contacts each, and the rolling column's 3; the previous
        load gathered all 35 on every processor), every step goes by the
        halo, and the states are the uninterrupted serial run's (1e-8;
        measured 2.2e-10 and 6.0e-10: the decomposed mesh's round-off of
        the positions, amplified by the settling pyramids, see
        Decompositions.test_restingNetworksOnTheirRanks). Restarted without
        the contacts, the difference is above 1e-7 (measured 2.2e-6): the
        test sees them."""
        parcels, size = pilesScene()
        t1, t2 = 0.0049, 0.0098
        kw = dict(size=size, cells=(12, 4, 4), deltaT=self.dt, writeInterval=49,
                  coeffs=self.coeffs, g=(0, 0, -9.81), forces=["gravity"])
        whole = BoxCase(os.path.join(WORK, "BedRestart_serialTime_whole"), endTime=t2, **kw)
        ref = last(whole.run(parcels))
        for n, cold in ((2, False), (3, False), (2, True)):
            parts = BoxCase(os.path.join(WORK, "BedRestart_serialTime_np%d%s" % (n, "_cold" * cold)),
                            endTime=t1, **kw)
            parts.run(parcels)
            if cold:
                for f in self.carriedFiles(parts, 1, t1):
                    os.remove(f)
            parts.decompose(n, latestTime=True)
            for f in self.carriedFiles(parts, n, t1):
                self.assertEqual(os.path.isfile(f), not cold, f)
            restarted = last(parts.restart(t2, nProcs=n))
            worst = worstDifference(ref, restarted)
            steps = re.findall(r"trajectory: [^\n]*", parts.log)
            self.assertEqual(len(steps), 49)
            if cold:
                self.assertNotIn("trajectory restart:", parts.log)
                self.assertGreater(worst, 1e-7)
                print("RESULT bedRestart_serialTime_cold max_difference=%g" % worst)
                continue
            m = re.search(r"trajectory restart: (\d+) resting contacts carried from \S+ "
                          r"\(at most (\d+) held by one processor\)", parts.log)
            self.assertIsNotNone(m, "no carried contacts read at the restart")
            carried, most = int(m.group(1)), int(m.group(2))
            self.assertEqual(carried, 35)
            self.assertLessEqual(most, {2: 19, 3: 19}[n])
            halo = [l for l in steps if ", replicated 0," in l]
            self.assertEqual(len(halo), len(steps))
            self.assertLess(worst, 1e-8, "nProcs %d" % n)
            print("RESULT bedRestart_serialTime_np%d carried=%d most_held=%d max_difference=%g"
                  % (n, carried, most, worst))

    def test_withoutCarriedImpulses(self):
        ref, parts = self.cases("pile", 1, tag="_cold")
        for f in self.carriedFiles(parts, 1):
            os.remove(f)
        restarted = last(parts.restart(self.t2))
        self.assertNotIn("trajectory restart:", parts.log)
        worst = worstDifference(ref, restarted)
        self.assertGreater(worst, 1e-10)
        print("RESULT bedRestart_cold max_difference=%g" % worst)


class LargeIdentities(unittest.TestCase):
    """Parcels whose origId is near the top of a 32-bit label (2^31 - 21 ..
    2^31 - 1) and origProc 7 give the states of the same pile numbered
    0 .. 19 from origProc 0 (1e-10), serially and on 2 ranks: identities
    travel as labels and key the resting contacts whole."""

    def run_(self, name, parcels, L, n, relabel):
        case = BoxCase(os.path.join(WORK, name), size=(L, L, L), cells=(4, 4, 4), deltaT=1e-4,
                       endTime=0.04, writeInterval=400, coeffs=BedRestart.coeffs,
                       g=(0, 0, -9.81), forces=["gravity"])
        case.write(parcels)
        case.prepare()
        if relabel:
            d = os.path.join(case.path, "0", "lagrangian", "kinematicCloud")
            for field, value in (("origId", lambda i: 2 ** 31 - 1 - len(parcels) + i),
                                 ("origProcId", lambda i: 7)):
                relabelField(os.path.join(d, field), value)
        if n > 1:
            case.solveParallel(n)
        else:
            case.solve()
        return last(case.states())

    def test_nearLabelLimit(self):
        parcels, L = bedScene("pile")
        for n in (1, 2):
            small = self.run_("LargeIds_small%d" % n, parcels, L, n, False)
            large = self.run_("LargeIds_large%d" % n, parcels, L, n, True)
            self.assertEqual([p.origId for p in large],
                             [2 ** 31 - 21 + i for i in range(20)])
            self.assertEqual({p.origProc for p in large}, {7})
            worst = max(max(dist(p.x, q.x) / R, dist(p.U, q.U), R * dist(p.omega, q.omega))
                        for p, q in zip(small, large))
            self.assertLess(worst, 1e-10, "nProcs %d" % n)
            print("RESULT largeIdentities_np%d max_difference=%g" % (n, worst))


def relabelField(path, value):
    """Rewrite a lagrangian label field (a list, or uniform: N{v}): element
    i becomes value(i)."""
    with open(path) as f:
        text = f.read()
    m = re.search(r"\n(\d+)\n?(\(\n.*?\n\)|\{-?\d+\})", text, re.S)
    n = int(m.group(1))
    body = "%d\n(\n%s\n)" % (n, "\n".join(str(value(i)) for i in range(n)))
    with open(path, "w") as f:
        f.write(text[:m.start(1)] + body + text[m.end(2):])


class CloudOrder(unittest.TestCase):
    """The cloud reordered by cell in every step (sortInterval 1: each parcel
    replaced by a copy) gives the states of a cloud never reordered
    (sortInterval 0): positions, velocities, spins of a gas under gravity
    with walls, in serial and on 2 ranks."""

    @staticmethod
    def descents(case, t, L):
        """Fraction of consecutive parcels, in the order written at time t,
        whose cell index (6 x 6 x 6 cells, x fastest) decreases."""
        cells = []
        with open(os.path.join(case.path, "parcels.dat")) as f:
            for line in f:
                v = line.split()
                if v and not line.startswith("#") and abs(float(v[0]) - t) < 1e-9:
                    i = [min(5, int(float(c) / L * 6)) for c in v[3:6]]
                    cells.append(i[0] + 6 * (i[1] + 6 * i[2]))
        return sum(b < a for a, b in zip(cells, cells[1:])) / (len(cells) - 1)

    def test_sortedEveryStep(self):
        parcels, L = Restart().scene()
        base = {"e": 0.9, "mu": 0.3, "walls": {"walls": {"e": 0.8, "mu": 0.2}}}
        for n in (1, 2):
            runs, cases = {}, {}
            for interval in (0, 1):
                case = BoxCase(os.path.join(WORK, "CloudOrder%d_np%d" % (interval, n)),
                               size=(L, L, L), cells=(6, 6, 6), deltaT=1e-4, endTime=0.01,
                               writeInterval=25, coeffs=dict(base, sortInterval=interval),
                               g=(0, 0, -9.81), forces=["gravity"])
                runs[interval] = case.run(parcels, nProcs=n)
                cases[interval] = case
                self.assertIn("trajectory cloud order: " +
                              ("by cell, every 1 steps" if interval else "as the cloud keeps it"),
                              case.log)
            if n == 1:
                # the written order: by cell (as sorted at the start of the
                # last step) with sorting, the scene's random order without
                self.assertLess(self.descents(cases[1], 0.01, L), 0.1)
                self.assertGreater(self.descents(cases[0], 0.01, L), 0.3)
            worst = 0.0
            self.assertEqual(sorted(runs[0]), sorted(runs[1]))
            for t in runs[0]:
                self.assertEqual(len(runs[0][t]), len(parcels))
                for p, q in zip(runs[0][t], runs[1][t]):
                    self.assertEqual((p.origProc, p.origId), (q.origProc, q.origId))
                    worst = max(worst, dist(p.x, q.x) / R, dist(p.U, q.U), R * dist(p.omega, q.omega))
            self.assertLess(worst, 1e-10, "nProcs %d" % n)
            print("RESULT cloudOrder_np%d max_difference=%g" % (n, worst))


class Decompositions(unittest.TestCase):
    """The result does not depend on how the cloud is laid out: the states
    on 1, 2, 3 and 4 ranks, decomposed 'simple' (slabs along x) and at
    random (every cell to a rank at random: Debian's v1912 has no scotch,
    and a random layout puts nearly every parcel next to another rank), with the cloud never reordered (sortInterval 0) and reordered
    by cell in every step (1), are those of the serial run (1e-10: the
    bodies are resolved in the order of their identities everywhere, so
    the same arithmetic is done; what is left is the written precision),
    and so are the step's figures combined over the ranks (collisions.dat:
    pair and wall collisions, the most events of one parcel and the
    resting contacts in every step exactly, the energy dissipated to
    1e-12 of the run's total: sums in another order). Scenes: the boundary scene (pairs, a cradle and wall impacts on the
    slab boundaries) and a gas of 200 spheres under gravity with walls for
    100 steps. The halo must carry the decomposed steps (copies held, the
    check passing in most steps). No rank holds every wall face: on 4
    slabs the most wall faces one rank held in a step is below the total
    (each holds those near its parcels; a random layout spreads a rank's
    parcels over the whole box, so there it may hold them all)."""

    coeffs = {"e": 0.9, "mu": 0.3, "walls": {"walls": {"e": 0.8, "mu": 0.2}}}

    def runs(self, name, parcels, **kw):
        reference = None
        worst, halo, replicated = 0.0, 0, 0
        for n in (1, 2, 3, 4):
            for method in (("simple",) if n == 1 else ("simple", "random")):
                for interval in (0, 1):
                    case = BoxCase(os.path.join(WORK, "Decomp_%s_%d%s%d" % (name, n, method, interval)),
                                   coeffs=dict(self.coeffs, sortInterval=interval), **kw)
                    states = case.run(parcels, nProcs=n, method=method)
                    rows = read_collisions(case)
                    if reference is None:
                        reference, referenceRows = states, rows
                        total = sum(r["dissipated"] for r in rows)
                        continue
                    self.assertEqual(len(rows), len(referenceRows))
                    for k, (r, q) in enumerate(zip(rows, referenceRows)):
                        for column in ("pair", "wall", "maxEvents", "resting"):
                            self.assertEqual(r[column], q[column], "%s, step %d, %d ranks, %s"
                                             % (column, k + 1, n, method))
                        self.assertLess(abs(r["dissipated"] - q["dissipated"]), 1e-12 * total,
                                        "dissipated, step %d, %d ranks, %s" % (k + 1, n, method))
                    self.assertEqual(sorted(states), sorted(reference))
                    for t in reference:
                        d = worstDifference(reference[t], states[t])
                        self.assertLess(d, 1e-10, "%d ranks, %s, sortInterval %d, t = %g"
                                        % (n, method, interval, t))
                        worst = max(worst, d)
                    if n > 1:
                        halo += len(re.findall(r", replicated 0, copies [1-9]", case.log))
                        replicated += case.log.count(", replicated 1,")
                    if n == 4 and method == "simple":
                        total = int(re.search(r"trajectory wall faces: (\d+)", case.log).group(1))
                        held = max(int(m) for m in re.findall(r"most wall faces (\d+)", case.log))
                        self.assertLess(held, total, "a rank held every wall face")
                        faces = "%d_of_%d" % (held, total)
        print("RESULT decompositions_%s max_difference=%g halo_steps=%d replicated_steps=%d"
              " most_wall_faces_held_on_4_slabs=%s"
              % (name, worst, halo, replicated, faces))
        return halo, replicated

    def test_boundaryScene(self):
        parcels, dt = boundaryScene()
        halo, replicated = self.runs("boundary", parcels, deltaT=dt, endTime=3 * dt,
                                     cells=(20, 20, 20))
        self.assertGreater(halo, replicated)

    def test_restingNetworksOnTheirRanks(self):
        """Resting networks each on one rank are resolved there by the halo
        (steps with resting contacts, no copy in a network of own parcels),
        exactly as the replicated step resolves them on the same
        decomposition: the states of 'parallel replicated' on 2, 3 and 4
        slabs, sortInterval 0 and 1 (1e-13). At random on 2 ranks the
        pyramids span the ranks, whose sweeps solve them together: the
        replicated states within the sweeps' tolerance. The
        rolling sphere's network changes rank (its carried contact goes
        along with a replicated step). Against the serial run 1e-10 only
        over the first 40 steps: a decomposed mesh gives the parcels'
        positions from other tets, a round-off difference, and the settling
        pyramids amplify it (measured on 2 slabs: 6e-14 at 1 ms, 4e-12 at
        2 ms, 1.5e-11 at 4 ms, 3.7e-10 at 6 ms, 4.5e-9 at 8 ms; in
        replicated runs as much as with the halo; the serial run against
        itself with other round-off, the tracker's segments, alike)."""
        parcels, size = pilesScene()
        kw = dict(size=size, cells=(12, 4, 4), deltaT=1e-4, endTime=0.008, writeInterval=20,
                  g=(0, 0, -9.81), forces=["gravity"])
        coeffs = dict(BedRestart.coeffs)
        serial = BoxCase(os.path.join(WORK, "Decomp_piles_1"), coeffs=coeffs, **kw).run(parcels)
        worstSerial, worstReplicated, haloResting, halo, replicated = 0.0, 0.0, 0, 0, 0
        worstShared = 0.0
        for n, method, interval in ((2, "simple", 0), (3, "simple", 0), (4, "simple", 0),
                                    (2, "simple", 1), (2, "random", 0)):
            runs = {}
            for parallel in ("halo", "replicated"):
                case = BoxCase(os.path.join(WORK, "Decomp_piles_%d%s%d_%s" % (n, method, interval, parallel)),
                               coeffs=dict(coeffs, sortInterval=interval, parallel=parallel), **kw)
                runs[parallel] = case.run(parcels, nProcs=n, method=method)
                if parallel == "halo" and method == "simple":
                    for line in re.findall(r"trajectory: [^\n]*", case.log):
                        if ", replicated 0," in line:
                            halo += 1
                            haloResting += bool(re.search(r", resting [1-9]", line))
                        else:
                            replicated += 1
            self.assertEqual(sorted(runs["halo"]), sorted(serial))
            for t in serial:
                # at random the pyramids span the ranks: their networks are
                # solved by the ranks together, within the sweeps' tolerance
                # (1e-3 of the resting speed a correction, ten corrections;
                # positions that over the time run, in R)
                shared = 1e-2 * 9.81 * kw["deltaT"] * max(1.0, t / R)
                d = worstDifference(runs["halo"][t], runs["replicated"][t])
                self.assertLess(d, shared if method == "random" else 1e-13,
                                "halo against replicated, %d ranks, %s, sortInterval %d, t = %g"
                                % (n, method, interval, t))
                if method == "random":
                    worstShared = max(worstShared, d)
                    continue
                worstReplicated = max(worstReplicated, d)
                if t > 0.004 + 1e-12:
                    continue
                d = worstDifference(serial[t], runs["halo"][t])
                self.assertLess(d, 1e-10, "against serial, %d ranks, %s, sortInterval %d, t = %g"
                                % (n, method, interval, t))
                worstSerial = max(worstSerial, d)
        # the piles rest through the run; the rolling sphere crossed x = L/2
        for roller in serial[max(serial)][-2:]:
            self.assertGreater(roller.x[0], 0.5 * size[0] + 0.5 * R)
        # the column's crossings too: its contacts go with it
        self.assertEqual(replicated, 0)
        self.assertGreater(haloResting, 0.9 * halo)
        print("RESULT restingNetworks against_serial=%g halo_against_replicated=%g halo_steps=%d"
              " with_resting_contacts=%d replicated_steps=%d shared_at_random=%g"
              % (worstSerial, worstReplicated, halo, haloResting, replicated, worstShared))

    def test_gasUnderGravity(self):
        parcels, L = Restart().scene()
        halo, replicated = self.runs("gas", parcels, size=(L, L, L), cells=(6, 6, 6), deltaT=1e-4,
                                     endTime=0.01, writeInterval=25, g=(0, 0, -9.81),
                                     forces=["gravity"])
        self.assertGreater(halo, 4 * replicated)


if __name__ == "__main__":
    unittest.main()
