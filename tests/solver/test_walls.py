"""Wall faces of any shape through the solver (icoUncoupledKinematicParcel-
Foam): the edge and the corner of a box-shaped obstacle, and a non-convex
(L-shaped) floor face of a hand-written polyMesh.

Expected states come from the wall limit of the closure written here
(doc/theory.md, "The collision closure" and "Walls", the sphere against a resting wall with the
contact normal from the centre to the touching point), independent of the
code under test. Tolerances: 1e-9 relative on velocities (ASCII states with
17 digits), 1e-12 m on positions.
"""

import math
import os
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "applications", "scripts"))
sys.path.insert(0, HERE)

from vectors import add, cross, dot, mul, norm, sub  # noqa: E402
from trajectoryCase import BoxCase, Parcel, foam_file  # noqa: E402

WORK = os.environ.get("TC_TEST_WORK", os.path.join(tempfile.gettempdir(), "trajectoryCollisionTests"))




def wallClosure(U, omega, r, n, e, f):
    """A sphere (velocity U, spin omega, radius r) on a resting wall, n the
    unit normal from the centre to the contact. Returns (U', omega')."""
    Gc = add(U, mul(r, cross(omega, n)))
    Gct = sub(Gc, mul(dot(Gc, n), n))
    nG0 = dot(n, U)
    if f * (1 + e) * nG0 < (2 / 7) * norm(Gct):
        t = mul(1 / norm(Gct), Gct)
        J = mul(nG0 * (1 + e), add(n, mul(f, t)))
        A = mul(2.5 * nG0 * f * (1 + e), cross(n, t))
    else:
        J = add(mul((1 + e) * nG0, n), mul(2 / 7, Gct))
        A = mul(5 / 7, cross(n, Gct))
    return sub(U, J), sub(omega, mul(1 / r, A))


class ObstacleCase(BoxCase):
    """The box [0, 3a]^3 in 3x3x3 blocks with the middle block left out: a
    cube obstacle [a, 2a]^3 inside, all boundary faces the wall 'walls'."""

    A = 0.01

    def _writeMesh(self):
        a = self.A
        vertices = ["(%r %r %r)" % (i * a, j * a, k * a)
                    for k in range(4) for j in range(4) for i in range(4)]

        def v(i, j, k):
            return i + 4 * j + 16 * k
        blocks = []
        for k in range(3):
            for j in range(3):
                for i in range(3):
                    if (i, j, k) == (1, 1, 1):
                        continue
                    blocks.append("hex (%d %d %d %d %d %d %d %d) (2 2 2) simpleGrading (1 1 1)" % (
                        v(i, j, k), v(i + 1, j, k), v(i + 1, j + 1, k), v(i, j + 1, k),
                        v(i, j, k + 1), v(i + 1, j, k + 1), v(i + 1, j + 1, k + 1),
                        v(i, j + 1, k + 1)))
        body = """
convertToMeters 1;
vertices ( %s );
blocks ( %s );
edges ();
boundary ();
defaultPatch { name walls; type wall; }
mergePatchPairs ();
""" % ("\n".join(vertices), "\n".join(blocks))
        foam_file(os.path.join(self.path, "system/blockMeshDict"), "dictionary",
                  "blockMeshDict", body)


class LPrismCase(BoxCase):
    """One cell: an L-shaped prism, its floor (z = 0) the non-convex hexagon
    (0,0) (2a,0) (2a,a) (a,a) (a,2a) (0,2a), height a; the floor is the
    wall patch 'floor', the other faces the wall patch 'walls'. Written as
    a polyMesh (no blockMesh)."""

    A = 0.01
    L = [(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)]

    def _writeMesh(self):
        a = self.A
        pts = [(x * a, y * a, 0.0) for x, y in self.L] + [(x * a, y * a, a) for x, y in self.L]
        m = len(self.L)
        # boundary faces, normals out of the cell: the floor clockwise seen
        # from above, the top counter-clockwise, the sides along the L
        floor = [list(reversed(range(m)))]
        top = [[m + k for k in range(m)]]
        sides = [[k, (k + 1) % m, m + (k + 1) % m, m + k] for k in range(m)]
        faces = floor + top + sides
        mesh = os.path.join(self.path, "constant/polyMesh")
        os.makedirs(mesh, exist_ok=True)
        foam_file(os.path.join(mesh, "points"), "vectorField", "points",
                  "\n%d\n(\n%s\n)\n" % (len(pts), "\n".join("(%r %r %r)" % p for p in pts)))
        foam_file(os.path.join(mesh, "faces"), "faceList", "faces",
                  "\n%d\n(\n%s\n)\n" % (len(faces), "\n".join(
                      "%d(%s)" % (len(f), " ".join(map(str, f))) for f in faces)))
        foam_file(os.path.join(mesh, "owner"), "labelList", "owner",
                  "\n%d\n(\n%s\n)\n" % (len(faces), "\n".join("0" for _ in faces)))
        foam_file(os.path.join(mesh, "neighbour"), "labelList", "neighbour", "\n0\n(\n)\n")
        foam_file(os.path.join(mesh, "boundary"), "polyBoundaryMesh", "boundary", """
2
(
    floor { type wall; inGroups 1(wall); nFaces 1; startFace 0; }
    walls { type wall; inGroups 1(wall); nFaces %d; startFace 1; }
)
""" % (len(faces) - 1))

    def _writeFluidIco(self):
        super()._writeFluidIco()
        foam_file(os.path.join(self.path, "0/U"), "volVectorField", "U", """
dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 0);
boundaryField { ".*" { type noSlip; } }
""")

    def prepare(self):
        self._run(["trajectoryParcels", "-init", "scene.dat"], "trajectoryParcels.init")


class WallTest(unittest.TestCase):
    def assertVecClose(self, a, b, tol, msg=""):
        scale = max(norm(a), norm(b), 1e-300)
        self.assertLessEqual(norm(sub(a, b)), tol * scale, "%s: %s != %s" % (msg, a, b))

    def assertPointClose(self, a, b, tol, msg=""):
        self.assertLessEqual(norm(sub(a, b)), tol, "%s: %s != %s" % (msg, a, b))


class ObstacleEdgeAndCorner(WallTest):
    """A sphere flying at the obstacle's corner along the diagonal touches
    the corner point (head-on: reflected by e); one flying at the middle of
    its vertical edge, with speed along the edge and spin, touches the edge
    (normal from the centre to the edge, closure with friction)."""

    def test_edgeAndCorner(self):
        dt, r, v, e, f = 1e-4, 0.001, 2.0, 0.7, 0.3
        a = ObstacleCase.A
        corner = (2 * a, 2 * a, 2 * a)
        d3 = mul(1 / math.sqrt(3), (1, 1, 1))
        # corner: touching at half the step
        c0 = add(corner, mul(r + v * 0.5 * dt, d3))
        pCorner = Parcel(c0, mul(-v, d3), d=2 * r)
        # edge x = y = 2a, z in [a, 2a]: approach along -(1,1,0)/sqrt 2,
        # with 0.5 m/s along z and some spin
        d2 = mul(1 / math.sqrt(2), (1, 1, 0))
        vn, vz = 1.5, 0.5
        e0 = add((2 * a, 2 * a, 1.5 * a), mul(r + vn * 0.5 * dt, d2))
        e0 = sub(e0, (0, 0, vz * 0.5 * dt))
        spin = (0.0, 0.0, 200.0)
        pEdge = Parcel(e0, add(mul(-vn, d2), (0, 0, vz)), omega=spin, d=2 * r)

        case = ObstacleCase(os.path.join(WORK, "ObstacleEdgeAndCorner"), deltaT=dt, endTime=dt,
                            coeffs={"e": 0.9, "mu": 0.1, "walls": {"walls": {"e": e, "mu": f}}})
        out = case.run([pCorner, pEdge])[dt]
        c, ed = out

        # corner: head-on, no slip: U' = -e U, the sphere touched at r
        self.assertVecClose(c.U, mul(e * v, d3), 1e-9, "corner U")
        self.assertPointClose(c.x, add(corner, mul(r + e * v * 0.5 * dt, d3)), 1e-12, "corner x")
        self.assertLessEqual(norm(c.omega), 1e-9 * v / r, "corner omega")

        # edge: normal from the centre to the edge at contact
        n = mul(-1, d2)
        U1, w1 = wallClosure(pEdge.U, spin, r, n, e, f)
        self.assertVecClose(ed.U, U1, 1e-9, "edge U")
        self.assertVecClose(ed.omega, w1, 1e-9, "edge omega")
        contact = add((2 * a, 2 * a, 1.5 * a), mul(r, d2))
        self.assertPointClose(ed.x, add(contact, mul(0.5 * dt, U1)), 1e-12, "edge x")


class NonConvexFace(WallTest):
    """Spheres dropped onto the L-shaped floor: in the upper arm, the lower
    arm and the corner square they bounce off the face's interior with the
    sphere surface (centre r above the floor at the contact)."""

    def test_lShapedFloor(self):
        dt, r, vn, e = 1e-4, 0.001, 1.0, 0.6
        a = LPrismCase.A
        spots = [(0.5 * a, 1.5 * a), (1.5 * a, 0.5 * a), (0.5 * a, 0.5 * a), (0.8 * a, 1.8 * a)]
        parcels = [Parcel((x, y, r + vn * 0.5 * dt), (0, 0, -vn), d=2 * r) for x, y in spots]
        case = LPrismCase(os.path.join(WORK, "NonConvexFace"), deltaT=dt, endTime=dt,
                          coeffs={"e": 0.9, "mu": 0.1,
                                  "walls": {"floor": {"e": e, "mu": 0.2}, "walls": {"e": 1, "mu": 0}}})
        out = case.run(parcels)[dt]
        self.assertEqual(len(out), len(spots))
        for (x, y), p in zip(spots, out):
            self.assertVecClose(p.U, (0, 0, e * vn), 1e-9, "U at %g %g" % (x, y))
            self.assertPointClose(p.x, (x, y, r + e * vn * 0.5 * dt), 1e-12, "x at %g %g" % (x, y))
        self.assertIn("trajectory wall patch floor", case.log)


if __name__ == "__main__":
    unittest.main()
