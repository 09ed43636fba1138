"""What the model supports in the case around it (README, "Using it
in your case"): a dynamic solver on a static mesh runs as the static solver
does (a moving mesh is refused: test_badInput.BadInput.test_movingMesh),
and two clouds on one mesh each collide among their own parcels only, with
a warning naming the other cloud.

Both scenes are head-on pairs of equal spheres (d = 2 mm, 1 m/s each,
e = 0.9) meeting within a step: the closed form is u' = -e u for each, and
the states written by the model are exact to round-off (test_trajectory),
hence the 1e-12 tolerances."""

import os
import shutil
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "applications", "scripts"))

from trajectoryCase import BoxCase, Parcel, foam_file  # noqa: E402
from collisionsDat import read_collisions  # noqa: E402

WORK = os.environ.get("TC_TEST_WORK", os.path.join(tempfile.gettempdir(), "trajectoryCollisionTests"))
E, V, D = 0.9, 1.0, 0.002
DT, END = 1e-4, 6e-3     # contact at 3.85e-3 s, within step 39; 60 steps


def headOn(axis, offset):
    """Two spheres approaching along axis (0: x, 1: y) through the box
    centre, shifted by offset across it; they touch after
    (0.0097 - D)/(2 V) = 3.85e-3 s."""
    a, b = [0.05 + offset, 0.05, 0.05], [0.05 + offset, 0.05, 0.05]
    a[axis], b[axis] = 0.0453, 0.0550
    u = [0.0, 0.0, 0.0]
    u[axis] = V
    return [Parcel(a, u, d=D), Parcel(b, [-c for c in u], d=D)]


def dumped(case, cloud):
    """The parcels of cloud at the latest time: [(U, origId)] by origId."""
    path = os.path.join(case.path, cloud + ".dat")
    case._run(["trajectoryParcels", "-dump", path, "-cloud", cloud, "-latestTime"],
              "trajectoryParcels.dump." + cloud)
    out = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            v = line.split()
            out.append((int(v[2]), tuple(float(c) for c in v[6:9])))
    return [U for _, U in sorted(out)]


class DynamicMesh(unittest.TestCase):
    def test_staticMeshWithDynamicSolver(self):
        """icoUncoupledKinematicParcelDyMFoam with dynamicFvMesh
        staticFvMesh: the mesh never moves, the model runs, one collision,
        u' = -e u exactly."""
        case = BoxCase(os.path.join(WORK, "Supported_staticDyM"), deltaT=DT, endTime=END,
                       writeInterval=60, coeffs={"e": E, "mu": 0.3},
                       solver="icoUncoupledKinematicParcelDyMFoam")
        case.write(headOn(0, 0.0))
        case.prepare()
        foam_file(os.path.join(case.path, "constant", "dynamicMeshDict"), "dictionary",
                  "dynamicMeshDict", "\ndynamicFvMesh   staticFvMesh;\n")
        case.solve()
        self.assertIn("Selecting dynamicFvMesh staticFvMesh", case.log)
        self.assertEqual(read_collisions(case)[-1]["sumPair"], 1)
        Ua, Ub = dumped(case, "kinematicCloud")
        self.assertAlmostEqual(Ua[0], -E * V, delta=1e-12)
        self.assertAlmostEqual(Ub[0], E * V, delta=1e-12)


class TwoClouds(unittest.TestCase):
    """Cloud kinematicCloud holds a pair along x, cloud secondCloud a pair
    along y 0.1 mm off the centre: the four spheres meet at the centre
    within the same step (the x pair touches at x = 0.04915 and 0.05115,
    y = 0.05; the y pair at x = 0.0501, y = 0.04915 and 0.05115, 1.2 mm
    from the x pair's spheres, closer than D). Each cloud's model sees its
    own pair only: one collision each, u' = -e u; the same four in one
    cloud collide among all four."""

    def setUp(self):
        self.x, self.y = headOn(0, 0.0), headOn(1, 0.0001)

    def test_eachCloudItsOwnParcels(self):
        case = BoxCase(os.path.join(WORK, "Supported_twoClouds"), deltaT=DT, endTime=END,
                       writeInterval=60, coeffs={"e": E, "mu": 0.3})
        case.write(self.x)
        case.prepare()
        shutil.copy(os.path.join(case.path, "constant", "kinematicCloudProperties"),
                    os.path.join(case.path, "constant", "secondCloudProperties"))
        with open(os.path.join(case.path, "scene2.dat"), "w") as f:
            for p in self.y:
                f.write(" ".join(repr(c) for c in p.x + p.U + p.omega + (p.d, p.rho)) + "\n")
        case._run(["trajectoryParcels", "-init", "scene2.dat", "-cloud", "secondCloud"],
                  "trajectoryParcels.init.secondCloud")
        rc, case.log = case._run(
            ["Test-trajectoryClouds", "-clouds", "(kinematicCloud secondCloud)"],
            "Test-trajectoryClouds")

        # the warning, once for each cloud, naming the other
        for cloud, other in (("kinematicCloud", "secondCloud"), ("secondCloud", "kinematicCloud")):
            line = "Cloud %s shares the mesh with the cloud(s) %s." % (cloud, other)
            self.assertTrue(line in case.log, "no line %r in the log" % line)
        self.assertEqual(case.log.count("parcels of different clouds do not collide"), 2)

        for cloud, axis in (("kinematicCloud", 0), ("secondCloud", 1)):
            self.assertEqual(read_collisions(case, cloud)[-1]["sumPair"], 1, cloud)
            Ua, Ub = dumped(case, cloud)
            self.assertAlmostEqual(Ua[axis], -E * V, delta=1e-12)
            self.assertAlmostEqual(Ub[axis], E * V, delta=1e-12)
            self.assertAlmostEqual(Ua[1 - axis], 0.0, delta=1e-12)

    def test_sameParcelsInOneCloud(self):
        """The control: the scene is one where the clouds would collide,
        so the first test tests something."""
        case = BoxCase(os.path.join(WORK, "Supported_oneCloud"), deltaT=DT, endTime=END,
                       writeInterval=60, coeffs={"e": E, "mu": 0.3})
        case.run(self.x + self.y)
        self.assertFalse("shares the mesh" in case.log)
        self.assertGreaterEqual(read_collisions(case)[-1]["sumPair"], 3)


if __name__ == "__main__":
    unittest.main()
