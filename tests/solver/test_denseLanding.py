"""A pile landing between hard walls, serially and on 2 ranks (short; the
study applications/studies/denseLanding.py runs the larger one).

200 glass spheres of 1 mm dropped into a slab 20 x 6 x 60 mm (hard walls,
e = 0.9, mu = 0.3, gravity, dt = 1e-4 s) for 0.4 s: they land by 0.3 s and
rest. Checked, serially and decomposed in two slabs across the pile (the
pile rests across the processor boundary: its resting networks are solved
by both processors together, restingExchange.H):
- nothing lost, nothing outside the slab or below the floor;
- the pile at rest: the collisions of the last 0.07 s are under 1 % of the
  landing's (a hard-sphere pile at rest holds its contacts without impacts;
  what remains are the short avalanches of its creep), and no sphere moves
  faster than 1 mm/s at the end (its fall from the top took 1 m/s);
- the decomposed pile is the serial one within the noise of a pile: the
  heights of its centre of mass and of its top within 0.08 d (the round-off
  of a decomposed mesh grows through the chaotic landing into a different
  pile of the same statistics; measured 0.015 d and 0.035 d).
"""

import os
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "applications", "scripts"))
sys.path.insert(0, os.path.join(HERE, "..", "..", "applications", "studies"))
from trajectoryCase import BoxCase, Parcel  # noqa: E402
from collisionsDat import read_collisions  # noqa: E402
import denseLanding as dl  # noqa: E402

WORK = os.environ.get("TC_TEST_WORK", tempfile.mkdtemp(prefix="trajectoryDenseLanding"))


class PileOnRanks(unittest.TestCase):
    def run_pile(self, nProcs):
        end = 0.4
        case = BoxCase(os.path.join(WORK, "PileOnRanks_%d" % nProcs), size=dl.SIZE, cells=(10, 3, 30),
                       deltaT=dl.DT, endTime=end, writeInterval=int(round(end / dl.DT)),
                       g=(0, 0, -9.81), forces=["gravity"],
                       coeffs=dict(dl.LAW, walls={"walls": dict(dl.LAW)}))
        states = case.run(dl.scene(200), nProcs=nProcs)
        return states[max(states)], read_collisions(case)

    def test_restsSeriallyAndOnRanks(self):
        heights = {}
        for nProcs in (1, 2):
            last, rows = self.run_pile(nProcs)
            self.assertEqual(len(last), 200)
            r = dl.D / 2
            for p in last:
                self.assertGreater(p.x[2], r * (1 - 1e-6))
                for a in range(3):
                    self.assertGreater(p.x[a], r * (1 - 1e-6))
                    self.assertLess(p.x[a], dl.SIZE[a] - r * (1 - 1e-6))
            landing = sum(x["pair"] + x["wall"] for x in rows if x["time"] <= 0.33 + 1e-12)
            rest = sum(x["pair"] + x["wall"] for x in rows if x["time"] > 0.33 + 1e-12)
            fastest = max(sum(u * u for u in p.U) ** 0.5 for p in last)
            z = sorted(p.x[2] for p in last)
            heights[nProcs] = (sum(z) / len(z) / dl.D, sum(z[-20:]) / 20 / dl.D)
            replicated = sum(x.get("replicated", 0) for x in rows)
            print("RESULT pileOnRanks nProcs=%d landing=%d rest=%d fastest=%.2g centre=%.3f top=%.3f "
                  "replicated=%d" % ((nProcs, landing, rest, fastest) + heights[nProcs] + (replicated,)))
            self.assertGreater(landing, 1000)
            self.assertLess(rest, 0.01 * landing)
            self.assertLess(fastest, 1e-3)
        for k in range(2):
            self.assertAlmostEqual(heights[1][k], heights[2][k], delta=0.08)


class BedOnRanks(unittest.TestCase):
    """A pile at rest (200 spheres, landed serially as above), run on for
    0.03 s serially, on 2 ranks (slabs across the pile) and on 3 (every
    cell to a rank at random: every sphere at a processor boundary). Its
    resting networks span the processors; they are solved together, sweep
    by sweep (restingExchange.H), not gathered: no step goes replicated.
    The decomposed solution agrees with the serial one within the sweeps'
    tolerance, not bit for bit (a Gauss-Seidel sweep within a processor is
    Jacobi across its boundary): the sweeps stop when no correction exceeds
    restingPrecision (1e-3) of the resting speed, so a velocity may differ
    by about that and a position by that times the time run. The bound
    asserted: every position within 0.03 s x 1e-3 restingSpeed x 10 (the
    factor covers the corrections that several contacts of one sphere left
    within the tolerance); velocities within 10 restingSpeed x 1e-3. The
    first step starts cold (no impulses carried) and may go replicated;
    with slabs none after it. With every cell at random every sphere is at
    a boundary, the sweeps are Jacobi throughout and reach their cap (50)
    in many steps (121 of 300 in one pile); what they leave approaching is
    taken by the step's collisions (wall collisions the serial run does not
    make), so there velocities agree within a tenth of the resting speed
    (measured 0.006 to 0.02) and positions within that times the time run.
    A step the halo check rejects is resolved replicated: a counted
    fallback, asserted under half (measured 1 to 7 of 300). The resting
    speed is the automatic one, 2 |g| deltaT."""

    END = 0.03

    @classmethod
    def setUpClass(cls):
        case = BoxCase(os.path.join(WORK, "BedOnRanks_settle"), size=dl.SIZE, cells=(10, 3, 30),
                       deltaT=dl.DT, endTime=0.4, writeInterval=4000,
                       g=(0, 0, -9.81), forces=["gravity"],
                       coeffs=dict(dl.LAW, walls={"walls": dict(dl.LAW)}))
        states = case.run(dl.scene(200))
        cls.bed = states[max(states)]

    def run_bed(self, nProcs, method):
        steps = int(round(self.END / dl.DT))
        case = BoxCase(os.path.join(WORK, "BedOnRanks_%d_%s" % (nProcs, method)), size=dl.SIZE,
                       cells=(10, 3, 30), deltaT=dl.DT, endTime=self.END, writeInterval=steps,
                       g=(0, 0, -9.81), forces=["gravity"],
                       coeffs=dict(dl.LAW, walls={"walls": dict(dl.LAW)}))
        parcels = [Parcel(p.x, p.U, p.omega, d=p.d, rho=p.rho) for p in self.bed]
        states = case.run(parcels, nProcs=nProcs, method=method)
        return states[max(states)], read_collisions(case)

    def test_sharedNetworksMatchSerial(self):
        serial, rows1 = self.run_bed(1, "simple")
        # the automatic resting speed: 2 |g| deltaT (twice the speed gravity
        # adds in a step)
        speed = 2 * 9.81 * dl.DT
        for nProcs, method in ((2, "simple"), (3, "random")):
            last, rows = self.run_bed(nProcs, method)
            self.assertEqual(len(last), len(serial))
            dx = max(max(abs(a - b) for a, b in zip(p.x, q.x)) for p, q in zip(last, serial))
            du = max(max(abs(a - b) for a, b in zip(p.U, q.U)) for p, q in zip(last, serial))
            # (the first step starts cold: no impulses carried, its
            # collisions may reach across the halo)
            replicated = sum(x.get("replicated", 0) for x in rows[1:])
            across = min(x.get("restingAcross", 0) for x in rows)
            resting = min(x["resting"] for x in rows)
            print("RESULT bedOnRanks nProcs=%d %s dx=%.3g m (%.3g d) du=%.3g m/s replicated=%d "
                  "restingAcross>=%d resting>=%d" % (nProcs, method, dx, dx / dl.D, du, replicated,
                                                      across, resting))
            self.assertGreater(across, 0)        # the networks do span the processors
            self.assertGreater(resting, 300)
            if method == "simple":
                self.assertEqual(replicated, 0)
            else:
                # every sphere at a boundary: the halo check still rejects
                # some steps (settling events of copies), counted fallback
                self.assertLess(replicated, 0.5 * len(rows))
            # converged sweeps (slabs); sweeps at their cap (random)
            within = 1e-2 if method == "simple" else 0.1
            self.assertLess(dx, self.END * within * speed)
            self.assertLess(du, within * speed)


if __name__ == "__main__":
    unittest.main()
