#!/usr/bin/python3
"""coreScene (the physics core alone on a box scene, applications/coreScene)
against exact answers:

  - a gas of 40 spheres (e = 0.9, mu = 0.3, spin, walls e = 0.8, mu = 0.2),
    no gravity: the states at the output times equal the exact event-driven
    reference (hardSphereReference) to 1e-9 d in position and 1e-9 of the
    speed scale in velocity (both exact; the difference is round-off,
    amplified by the collisions), at a time step of 1/4 of the output
    interval; the collision counts are equal;
  - one sphere in free fall (g = -9.81 m/s^2, no contact): x(t) =
    x0 + u0 t + g t^2/2 and u(t) = u0 + g t to round-off (1e-12 relative to
    the fall), which OpenFOAM's first-order tracker does not give;
  - a bad option is refused with a message naming it and exit status 2.

Usage: test_coreScene.py CORESCENE HARDSPHEREREFERENCE
"""
import os
import random
import subprocess
import sys
import tempfile
import unittest

CORE, REFERENCE = None, None
D = 1e-3


def write_scene(path, spheres):
    with open(path, "w") as f:
        for x, u, w in spheres:
            f.write(" ".join(repr(c) for c in x + u + w + (D, 2500.0)) + "\n")


def read_states(path):
    out = {}
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            v = [float(c) for c in line.split()]
            out.setdefault(v[0], []).append(v[3:12])
    return out


def read_counts(path):
    with open(path) as f:
        rows = [l.split() for l in f if not l.startswith("#")]
    return int(rows[-1][1]), int(rows[-1][2])


class CoreScene(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="coreScene")

    def run_tool(self, exe, args, cwd):
        r = subprocess.run([exe] + args, cwd=cwd, capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        return r.stdout

    def test_gas_equals_reference(self):
        rng = random.Random(5)
        L = 0.008
        sites = [(i, j, k) for i in range(4) for j in range(4) for k in range(4)]
        rng.shuffle(sites)
        spheres = []
        for s in sites[:40]:
            x = tuple((c + 0.5) * L / 4 + rng.uniform(-0.2 * D, 0.2 * D) for c in s)
            u = tuple(rng.gauss(0, 0.5) for _ in range(3))
            w = tuple(rng.gauss(0, 300.0) for _ in range(3))
            spheres.append((x, u, w))
        write_scene(os.path.join(self.dir, "scene.dat"), spheres)
        common = ["-scene", "scene.dat", "-box", repr(L), repr(L), repr(L), "-e", "0.9", "-mu", "0.3",
                  "-wallE", "0.8", "-wallMu", "0.2", "-times", "0.002", "0.004", "0.006"]
        self.run_tool(REFERENCE, common + ["-out", "ref.dat", "-counts", "refCounts.dat"], self.dir)
        out = self.run_tool(CORE, common + ["-dt", "0.0005", "-out", "core.dat", "-counts", "coreCounts.dat"],
                            self.dir)
        self.assertIn("cpu ", out)
        ref, core = read_states(os.path.join(self.dir, "ref.dat")), read_states(os.path.join(self.dir, "core.dat"))
        self.assertEqual(sorted(ref), sorted(core))
        for t in ref:
            for a, b in zip(ref[t], core[t]):
                for k in range(3):
                    self.assertAlmostEqual(a[k], b[k], delta=1e-9 * D, msg="x at t = %g" % t)
                    self.assertAlmostEqual(a[3 + k], b[3 + k], delta=1e-9, msg="U at t = %g" % t)
                    self.assertAlmostEqual(a[6 + k], b[6 + k], delta=1e-9 / D, msg="omega at t = %g" % t)
        refCounts = read_counts(os.path.join(self.dir, "refCounts.dat"))
        self.assertGreater(refCounts[0], 20)     # the scene does collide
        self.assertGreater(refCounts[1], 10)
        self.assertEqual(refCounts, read_counts(os.path.join(self.dir, "coreCounts.dat")))

    def test_free_fall_exact(self):
        x0, u0, g = (0.005, 0.005, 0.09), (0.01, -0.005, 0.3), -9.81   # stays 0.5 mm off the walls
        write_scene(os.path.join(self.dir, "scene.dat"), [(x0, u0, (0.0, 0.0, 0.0))])
        self.run_tool(CORE, ["-scene", "scene.dat", "-box", "0.01", "0.01", "0.1", "-e", "0.9", "-mu", "0",
                             "-g", "0", "0", repr(g), "-dt", "0.01", "-times", "0.05", "0.1",
                             "-out", "core.dat"], self.dir)
        states = read_states(os.path.join(self.dir, "core.dat"))
        for t, s in states.items():
            a = (0.0, 0.0, g)
            fall = 0.5 * abs(g) * t * t
            for k in range(3):
                self.assertAlmostEqual(s[0][k], x0[k] + u0[k] * t + 0.5 * a[k] * t * t, delta=1e-12 * fall)
                self.assertAlmostEqual(s[0][3 + k], u0[k] + a[k] * t, delta=1e-12 * abs(g) * t)

    def test_bad_option(self):
        r = subprocess.run([CORE, "-scene", "x", "-dt", "-1"], capture_output=True, text=True)
        self.assertEqual(r.returncode, 2)
        self.assertIn("-dt", r.stderr)


if __name__ == "__main__":
    CORE, REFERENCE = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    unittest.main(argv=sys.argv[:1] + sys.argv[3:], verbosity=2)
