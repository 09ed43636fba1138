"""The trajectory collision model through the real solver
(icoUncoupledKinematicParcelFoam, fluid at rest, no fluid forces unless
stated): written states against analytic answers and an independent Python
implementation of the closure.

Tolerances: 1e-9 relative where the answer is exact (the states go through
ASCII files with 17 digits and a handful of floating-point operations);
looser ones are justified where they are used.
"""

import math
import os
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(HERE, "..", "..", "applications", "scripts"))
sys.path.insert(0, HERE)

from vectors import add, cross, dot, mul, norm, sub  # noqa: E402
from trajectoryCase import BoxCase, Parcel  # noqa: E402
from collisionsDat import read_collisions  # noqa: E402

WORK = os.environ.get("TC_TEST_WORK", os.path.join(tempfile.gettempdir(), "trajectoryCollisionTests"))
CENTRE = (0.05, 0.05, 0.05)



def closure(p1, p2, n, e, f, beta0=0.0):
    """Independent implementation of doc/theory.md, "The collision closure" (n from 1 to 2),
    with Walton's tangential restitution beta0 of the sticking regime (the
    tangential contact velocity ends at -beta0 of itself).
    Returns (u1, u2, w1, w2, regime)."""
    r1, r2 = p1.d / 2, p2.d / 2
    m1, m2 = p1.mass, p2.mass
    G0 = sub(p1.U, p2.U)
    Gc = add(G0, add(mul(r1, cross(p1.omega, n)), mul(r2, cross(p2.omega, n))))
    Gct = sub(Gc, mul(dot(Gc, n), n))
    nG0 = dot(n, G0)
    k1, k2 = m2 / (m1 + m2), m1 / (m1 + m2)
    # sliding when (n.G0)/|Gct| < (2/7)(1+beta0)/(f (1+e)), without division
    if f * (1 + e) * nG0 < (2 / 7) * (1 + beta0) * norm(Gct):
        t = mul(1 / norm(Gct), Gct)
        J = mul(nG0 * (1 + e), add(n, mul(f, t)))
        A = mul(2.5 * nG0 * f * (1 + e), cross(n, t))
        regime = "sliding"
    else:
        J = add(mul((1 + e) * nG0, n), mul(2 / 7 * (1 + beta0), Gct))
        A = mul(5 / 7 * (1 + beta0), cross(n, Gct))
        regime = "sticking"
    u1 = sub(p1.U, mul(k1, J))
    u2 = add(p2.U, mul(k2, J))
    w1 = sub(p1.omega, mul(k1 / r1, A))
    w2 = sub(p2.omega, mul(k2 / r2, A))
    return u1, u2, w1, w2, regime


def patchValues(case, time, field, patch):
    """The face values of a volScalarField on a patch at a written time."""
    from trajectoryCase import read_patch_values
    return read_patch_values(case.path, time, field, patch)


class SolverTest(unittest.TestCase):
    def assertVecClose(self, a, b, tol, msg=""):
        scale = max(norm(a), norm(b), 1e-300)
        self.assertLessEqual(norm(sub(a, b)), tol * scale,
                             "%s: %s != %s" % (msg, a, b))

    def case(self, name, **kw):
        return BoxCase(os.path.join(WORK, self.__class__.__name__ + "_" + name), **kw)


class HeadOn(SolverTest):
    """Head-on pair, e = 0.5, unequal masses, contact at 0.1, 0.5, 0.9 of a step."""

    def test_contactWithinStep(self):
        dt, e = 1e-4, 0.5
        for frac in (0.1, 0.5, 0.9):
            r1, r2, v1, v2 = 0.001, 0.0015, 1.2, -0.8
            gap = (v1 - v2) * frac * dt
            p1 = Parcel((0.05 - r1 - gap / 2, 0.05, 0.05), (v1, 0, 0), d=2 * r1, rho=2500)
            p2 = Parcel((0.05 + r2 + gap / 2, 0.05, 0.05), (v2, 0, 0), d=2 * r2, rho=7800)
            case = self.case("f%g" % frac, deltaT=dt, endTime=2 * dt,
                             coeffs={"e": e, "mu": 0.3})
            states = case.run([p1, p2])
            m1, m2 = p1.mass, p2.mass
            u1 = (m1 * v1 + m2 * v2 - m2 * e * (v1 - v2)) / (m1 + m2)
            u2 = (m1 * v1 + m2 * v2 + m1 * e * (v1 - v2)) / (m1 + m2)
            a, b = states[dt]
            self.assertAlmostEqual(a.U[0] / u1, 1, delta=1e-9)
            self.assertAlmostEqual(b.U[0] / u2, 1, delta=1e-9)
            tc = frac * dt
            x1 = p1.x[0] + v1 * tc + u1 * (dt - tc)
            x2 = p2.x[0] + v2 * tc + u2 * (dt - tc)
            self.assertAlmostEqual(a.x[0], x1, delta=1e-12)
            self.assertAlmostEqual(b.x[0], x2, delta=1e-12)
            # the next step moves them apart freely
            a2, b2 = states[2 * dt]
            self.assertAlmostEqual(a2.x[0], x1 + u1 * dt, delta=1e-12)
            rows = read_collisions(case)
            self.assertEqual(rows[-1]["sumPair"], 1)   # one pair collision in all

    def test_caseDictsInclude(self):
        """The copyable etc/caseDicts/trajectoryCoeffs, included as README
        shows and overridden: it parses, the override wins (u' from e = 0.5,
        not the file's 0.9), and the file's values are the model's defaults
        (the start-up lines of a run with the file equal those of a run
        with e and mu alone)."""
        dt, e, v = 1e-4, 0.5, 1.0
        r = 0.001
        p1 = Parcel((0.05 - r - 0.25 * v * dt, 0.05, 0.05), (v, 0, 0), d=2 * r)
        p2 = Parcel((0.05 + r + 0.25 * v * dt, 0.05, 0.05), (-v, 0, 0), d=2 * r)
        include = os.path.join(ROOT, "etc", "caseDicts", "trajectoryCoeffs")
        self.assertTrue(os.path.isfile(include))
        logs = {}
        for name, withInclude in (("included", True), ("plain", False)):
            case = self.case("caseDicts_" + name, deltaT=dt, endTime=dt,
                             coeffs={"e": e, "mu": 0.3})
            case.write([p1, p2])
            props = os.path.join(case.path, "constant", "kinematicCloudProperties")
            text = open(props).read()
            if withInclude:
                head = "trajectoryCoeffs\n{\n"
                self.assertIn(head, text)
                text = text.replace(head, head + '    #include "$TRAJECTORY_COLLISION_DIR'
                                    '/etc/caseDicts/trajectoryCoeffs"\n', 1)
                open(props, "w").write(text)
            case.prepare()
            case.solve()
            a, b = case.states()[dt]
            self.assertAlmostEqual(a.U[0], -e * v, delta=1e-9 * v)
            self.assertAlmostEqual(b.U[0], e * v, delta=1e-9 * v)
            logs[name] = [line.strip() for line in case.log.splitlines()
                          if line.strip().startswith("trajectory") and "cpu" not in line]
        self.assertTrue(logs["plain"])
        self.assertEqual(logs["included"], logs["plain"])


class ObliquePairs(SolverTest):
    """Oblique pairs with spin, both regimes, against the Python closure."""

    def run_pair(self, name, e, f, offset, spin1, spin2, beta0=None):
        dt = 1e-4
        r1, r2 = 0.001, 0.0007
        v1, v2 = (1.0, 0.0, 0.1), (-0.6, 0.05, 0.0)
        # place them so that they touch at 0.4 dt with the given offset
        t = 0.4 * dt
        G = sub(v1, v2)
        R = r1 + r2
        # contact configuration: d_c = x1 - x2 at contact, |d_c| = R
        dc = mul(-R, (math.sqrt(1 - offset ** 2), offset, 0.0))
        x2c = CENTRE
        x1c = add(x2c, dc)
        p1 = Parcel(sub(x1c, mul(t, v1)), v1, omega=spin1, d=2 * r1, rho=2500)
        p2 = Parcel(sub(x2c, mul(t, v2)), v2, omega=spin2, d=2 * r2, rho=4000)
        n = mul(-1 / R, dc)
        self.assertGreater(dot(n, G), 0)
        coeffs = {"e": e, "mu": f}
        if beta0 is not None:
            coeffs["beta0"] = beta0
        case = self.case(name, deltaT=dt, endTime=dt, coeffs=coeffs)
        a, b = case.run([p1, p2])[dt]
        u1, u2, w1, w2, regime = closure(p1, p2, n, e, f, beta0 or 0.0)
        self.assertVecClose(a.U, u1, 1e-9, "u1")
        self.assertVecClose(b.U, u2, 1e-9, "u2")
        self.assertVecClose(a.omega, w1, 1e-9, "w1")
        self.assertVecClose(b.omega, w2, 1e-9, "w2")
        self.assertVecClose(a.x, add(x1c, mul(dt - t, u1)), 1e-12, "x1")
        return regime

    def test_rotationOff(self):
        """rotation false: spins neither enter the contact velocity nor
        change; the velocities follow the closure without spin."""
        dt, e, f = 1e-4, 0.8, 0.3
        r1, r2 = 0.001, 0.0007
        v1, v2 = (1.0, 0.2, 0.0), (-0.6, 0.0, 0.1)
        t = 0.4 * dt
        R = r1 + r2
        dc = mul(-R, (math.sqrt(1 - 0.5 ** 2), 0.5, 0.0))
        x1c = add(CENTRE, dc)
        w1, w2 = (0, 0, 300), (100, 0, 0)
        p1 = Parcel(sub(x1c, mul(t, v1)), v1, omega=w1, d=2 * r1, rho=2500)
        p2 = Parcel(sub(CENTRE, mul(t, v2)), v2, omega=w2, d=2 * r2, rho=4000)
        case = self.case("rotationOff", deltaT=dt, endTime=dt,
                         coeffs={"e": e, "mu": f, "rotation": False})
        a, b = case.run([p1, p2])[dt]
        still1 = Parcel(p1.x, p1.U, omega=(0, 0, 0), d=p1.d, rho=p1.rho)
        still2 = Parcel(p2.x, p2.U, omega=(0, 0, 0), d=p2.d, rho=p2.rho)
        u1, u2, _, _, _ = closure(still1, still2, mul(-1 / R, dc), e, f)
        self.assertVecClose(a.U, u1, 1e-9, "u1")
        self.assertVecClose(b.U, u2, 1e-9, "u2")
        self.assertVecClose(a.omega, w1, 1e-12, "w1 unchanged")
        self.assertVecClose(b.omega, w2, 1e-12, "w2 unchanged")
        self.assertIn("rotation off", case.log)

    def test_sliding(self):
        self.assertEqual(self.run_pair("sliding", 0.9, 0.02, 0.6, (0, 0, 300), (100, 0, 0)), "sliding")

    def test_sticking(self):
        self.assertEqual(self.run_pair("sticking", 0.7, 0.8, 0.3, (0, 50, 0), (0, 0, -80)), "sticking")

    def test_tangentialRestitution(self):
        """beta0 (Walton): sticking reverses the tangential contact velocity
        to -beta0 of itself, sliding is unchanged; both regimes, both signs."""
        self.assertEqual(self.run_pair("beta0Sticking", 0.7, 0.8, 0.3, (0, 50, 0), (0, 0, -80),
                                       beta0=0.4), "sticking")
        self.assertEqual(self.run_pair("beta0StickingNegative", 0.7, 0.8, 0.3, (0, 50, 0),
                                       (0, 0, -80), beta0=-0.6), "sticking")
        self.assertEqual(self.run_pair("beta0Sliding", 0.9, 0.02, 0.6, (0, 0, 300), (100, 0, 0),
                                       beta0=0.4), "sliding")


def floorImpacts(angles, v, r, dt, spacing):
    """Spheres at speed v, theta degrees from the floor's normal (moving
    +x), touching the floor z = 0 at half the step, spacing apart in y."""
    parcels = []
    for k, deg in enumerate(angles):
        th = math.radians(deg)
        vt, vn = v * math.sin(th), v * math.cos(th)
        parcels.append(Parcel((0.01, 0.005 + spacing * k, r + vn * 0.5 * dt), (vt, 0, -vn), d=2 * r))
    return parcels


class WallAngles(SolverTest):
    """Spheres hitting the floor at 5..85 degrees: the closed forms of doc/theory.md."""

    def test_closedForms(self):
        dt, v, r, e, f = 1e-4, 2.0, 0.001, 0.8, 0.25
        tan_c = 3.5 * f * (1 + e)
        angles = list(range(5, 90, 5))
        parcels = floorImpacts(angles, v, r, dt, 0.005)
        case = self.case("floor", deltaT=dt, endTime=dt,
                         coeffs={"e": 0.5, "mu": 0.1, "walls": {"walls": {"e": e, "mu": f}},
                                 "erosion": {"patches": ["walls"],
                                             "models": ["finnie", "oka", "ecrc"]}})
        out = case.run(parcels)[dt]
        for deg, p0, p in zip(angles, parcels, out):
            th = math.radians(deg)
            vt, vn = v * math.sin(th), v * math.cos(th)
            self.assertAlmostEqual(p.U[2] / (e * vn), 1, delta=1e-9, msg=deg)
            if math.tan(th) < tan_c:
                self.assertAlmostEqual(p.U[0] / vt, 5 / 7, delta=1e-9, msg=deg)
                self.assertAlmostEqual(p.omega[1] * r / vt, 5 / 7, delta=1e-9, msg=deg)
            else:
                self.assertAlmostEqual(p.U[0] / vt, 1 - f * (1 + e) / math.tan(th), delta=1e-9, msg=deg)
                self.assertAlmostEqual(p.omega[1] * r / (2.5 * f * (1 + e) * vn), 1, delta=1e-9, msg=deg)
            # the sphere surface touched the floor: centre at r at the contact
            self.assertAlmostEqual(p.x[2], r + e * vn * 0.5 * dt, delta=1e-12, msg=deg)
        rows = read_collisions(case)
        self.assertEqual(rows[-1]["sumWall"], len(angles))   # wall collisions

        # Erosion of these impacts against independent formulas
        finnie = oka = ecrc = 0.0
        for deg, p0 in zip(angles, parcels):
            a = math.radians(90 - deg)          # from the surface
            m, U = p0.mass, v
            coeff = m * U * U / (2.7e9 * 2 * 2)
            finnie += coeff * (math.sin(2 * a) - 3 * math.sin(a) ** 2) if math.tan(a) < 1 / 3 \
                else coeff * 2 * math.cos(a) ** 2 / 6
            s_ = math.sin(a)
            oka += m * 6.154e-4 * (U / 104) ** 2.35 * (p0.d / 326e-6) ** 0.19 \
                * s_ ** 0.8 * (1 + 1.8 * (1 - s_)) ** 1.3
            F = 5.40 * a - 10.11 * a ** 2 + 10.93 * a ** 3 - 6.33 * a ** 4 + 1.42 * a ** 5
            ecrc += m * 2.17e-7 * 120 ** -0.59 * 0.2 * U ** 2.41 * F
        fields = {name: patchValues(case, dt, "kinematicCloud" + name, "walls")
                  for name in ("Impacts", "ErosionFinnie", "ErosionOka", "ErosionECRC")}
        self.assertEqual(sum(fields["Impacts"]), len(angles))
        self.assertAlmostEqual(sum(fields["ErosionFinnie"]) / finnie, 1, delta=1e-9)
        self.assertAlmostEqual(sum(fields["ErosionOka"]) / oka, 1, delta=1e-9)
        self.assertAlmostEqual(sum(fields["ErosionECRC"]) / ecrc, 1, delta=1e-9)

    def test_tangentialRestitution(self):
        """Walls with beta0: in the sticking regime the contact point
        rebounds at -beta0 of its tangential velocity, v_t'/v_t =
        1 - (2/7)(1+beta0), r w' = (5/7)(1+beta0) v_t, below the critical
        angle tan(theta_c) = (7/2) f (1+e)/(1+beta0); above it the sliding
        closed forms of test_closedForms (beta0 plays no part)."""
        dt, v, r, e, f, beta0 = 1e-4, 2.0, 0.001, 0.8, 0.25, 0.4
        tan_c = 3.5 * f * (1 + e) / (1 + beta0)
        angles = list(range(5, 90, 10))
        parcels = floorImpacts(angles, v, r, dt, 0.01)
        case = self.case("floorBeta0", deltaT=dt, endTime=dt,
                         coeffs={"e": 0.5, "mu": 0.1,
                                 "walls": {"walls": {"e": e, "mu": f, "beta0": beta0}}})
        out = case.run(parcels)[dt]
        self.assertIn("beta0 = %g" % beta0, case.log)
        nSticking = 0
        for deg, p in zip(angles, out):
            th = math.radians(deg)
            vt, vn = v * math.sin(th), v * math.cos(th)
            self.assertAlmostEqual(p.U[2] / (e * vn), 1, delta=1e-9, msg=deg)
            if math.tan(th) < tan_c:
                nSticking += 1
                self.assertAlmostEqual(p.U[0] / vt, 1 - 2 / 7 * (1 + beta0), delta=1e-9, msg=deg)
                self.assertAlmostEqual(p.omega[1] * r / vt, 5 / 7 * (1 + beta0), delta=1e-9, msg=deg)
                # the contact point rebounds at -beta0 v_t
                self.assertAlmostEqual((p.U[0] - r * p.omega[1]) / vt, -beta0, delta=1e-9, msg=deg)
            else:
                self.assertAlmostEqual(p.U[0] / vt, 1 - f * (1 + e) / math.tan(th), delta=1e-9, msg=deg)
                self.assertAlmostEqual(p.omega[1] * r / (2.5 * f * (1 + e) * vn), 1, delta=1e-9, msg=deg)
        self.assertGreater(nSticking, 1)
        self.assertLess(nSticking, len(angles) - 1)


class Bouncing(SolverTest):
    """A sphere bouncing on the floor under gravity: apex heights fall by
    e^2 per bounce. The apex of a flight is z + w^2/(2g) from any state in
    it; the solver's explicit integration of gravity within a step makes
    this invariant drift by O(g dt/w) = 1e-3 relative here, so the ratio
    is checked to 3e-3."""

    def test_apexRatio(self):
        dt, g, e, r, h0 = 1e-4, 9.81, 0.8, 0.001, 0.04
        case = self.case("floor", deltaT=dt, endTime=0.36, writeInterval=25, g=(0, 0, -g),
                         forces=["gravity"],
                         coeffs={"e": 0.9, "mu": 0.0, "walls": {"walls": {"e": e, "mu": 0.0}}})
        states = case.run([Parcel((0.05, 0.05, h0), (0, 0, 0), d=2 * r)])
        apex = []
        last_sign = None
        times = sorted(states)
        flights = []
        for t in times:
            p = states[t][0]
            H = p.x[2] + p.U[2] ** 2 / (2 * g)
            sign = p.U[2] > 0
            if not flights or (sign and not last_sign):
                flights.append([])
            flights[-1].append(H)
            last_sign = sign
        apex = [max(fl) - r for fl in flights[1:] if fl]   # flights after bounces
        self.assertGreaterEqual(len(apex), 3, apex)
        first = (h0 - r)
        self.assertAlmostEqual(apex[0] / first, e * e, delta=3e-3)
        for a, b in zip(apex[:2], apex[1:3]):
            self.assertAlmostEqual(b / a, e * e, delta=3e-3)


class NewtonsCradle(SolverTest):
    """5 touching equal spheres, e = 1, mu = 0: the last leaves with the
    incoming velocity, the rest stay at rest."""

    def test_cradle(self):
        dt, v, r = 1e-4, 0.5, 0.001
        parcels = [Parcel((0.04 - 2 * r - 0.3 * v * dt, 0.05, 0.05), (v, 0, 0), d=2 * r)]
        for k in range(1, 5):
            parcels.append(Parcel((0.04 + 2 * r * (k - 1), 0.05, 0.05), (0, 0, 0), d=2 * r))
        out = self.case("five", deltaT=dt, endTime=dt, coeffs={"e": 1, "mu": 0}).run(parcels)[dt]
        for p in out[:4]:
            self.assertLess(norm(p.U), 1e-9 * v)
        self.assertAlmostEqual(out[4].U[0] / v, 1, delta=1e-9)
        self.assertLess(abs(out[4].U[1]) + abs(out[4].U[2]), 1e-9 * v)


class FastPair(SolverTest):
    """A pair closing 20 diameters per step, across several cells, collides
    exactly once at the right time."""

    def test_once(self):
        dt, r = 1e-4, 0.001
        closing = 20 * 2 * r / dt           # 400 m/s
        gap = 0.37 * closing * dt
        p1 = Parcel((0.05 - r - gap / 2, 0.05, 0.05), (closing / 2, 0, 0), d=2 * r)
        p2 = Parcel((0.05 + r + gap / 2, 0.05, 0.05), (-closing / 2, 0, 0), d=2 * r)
        case = self.case("twenty", deltaT=dt, endTime=2 * dt, cells=(20, 20, 20),
                         coeffs={"e": 1, "mu": 0})
        states = case.run([p1, p2])
        a, b = states[dt]
        self.assertAlmostEqual(a.U[0] / (-closing / 2), 1, delta=1e-9)
        self.assertAlmostEqual(b.U[0] / (closing / 2), 1, delta=1e-9)
        tc = 0.37 * dt
        self.assertAlmostEqual(a.x[0], p1.x[0] + closing / 2 * tc - closing / 2 * (dt - tc), delta=1e-10)
        rows = read_collisions(case)
        self.assertEqual([row["pair"] for row in rows], [1, 0])


class AdjustableTimeStep(SolverTest):
    """DPMFoam with adjustTimeStep (steps growing from 1e-5 s, cut to hit
    the write times) against icoUncoupledKinematicParcelFoam at a fixed
    step: both exact, so the same states at the write times."""

    def test_dpmFoamAgainstFixedSteps(self):
        import random
        r, L = 0.001, 0.03
        rnd = random.Random(4)
        parcels = []
        while len(parcels) < 100:
            x = tuple(rnd.uniform(2 * r, L - 2 * r) for _ in range(3))
            if all(norm(sub(x, p.x)) > 2.2 * r for p in parcels):
                parcels.append(Parcel(x, tuple(rnd.gauss(0, 0.5) for _ in range(3)),
                                      omega=tuple(rnd.gauss(0, 100) for _ in range(3)), d=2 * r))
        coeffs = {"e": 0.9, "mu": 0.3, "walls": {"walls": {"e": 0.8, "mu": 0.2}}}
        adjustable = self.case("dpm", size=(L, L, L), cells=(6, 6, 6), deltaT=1e-5, endTime=0.02,
                               writeInterval=0.005, coeffs=coeffs, solver="DPMFoam")
        adjustable.maxDeltaT = 3e-4
        a = adjustable.run(parcels)
        steps = [float(line.split()[-1]) for line in adjustable.log.splitlines()
                 if line.startswith("deltaT =")]
        self.assertGreater(len(set(steps)), 20)        # the step did vary
        fixed = self.case("fixed", size=(L, L, L), cells=(6, 6, 6), deltaT=1e-4, endTime=0.02,
                          writeInterval=50, coeffs=coeffs).run(parcels)
        collided = 0
        for t in sorted(fixed):
            for p, q in zip(fixed[t], a[t]):
                self.assertLess(norm(sub(p.x, q.x)), 1e-12)
                self.assertLess(norm(sub(p.U, q.U)), 1e-9 * max(norm(p.U), 1e-3))
            collided += sum(1 for p, p0 in zip(fixed[t], parcels) if norm(sub(p.U, p0.U)) > 0)
        self.assertGreater(collided, 50)



class SymmetryPlanes(SolverTest):
    """A quasi-2D slab six diameters thick with symmetry patches front and
    back (as the stock Goldschmidt bed): listed in `walls`, the sphere
    surface bounces off them with the entry's e and mu. The front is a
    symmetryPlane patch given e = 1, mu = 0 (the exact mirror: the normal
    velocity reversed, nothing else changed); the back is a symmetry patch
    given e = 0.8, mu = 0.25 (the wall closed forms of WallAngles)."""

    D, H, DT = 0.002, 0.012, 1e-4

    def slab(self, name, walls):
        return self.case(name, size=(0.1, 0.1, self.H), cells=(10, 10, 2), deltaT=self.DT,
                         endTime=self.DT, symmetry="z",
                         coeffs={"e": 0.9, "mu": 0.3, "walls": walls})

    def parcels(self):
        r, v, dt = self.D / 2, 2.0, self.DT
        out = []
        for k, deg in enumerate((10, 30, 60)):
            th = math.radians(deg)
            vt, vn = v * math.sin(th), v * math.cos(th)
            # one towards the front (z = 0), one towards the back (z = H),
            # each touching at half the step
            out.append(Parcel((0.02, 0.02 + 0.02 * k, r + vn * 0.5 * dt), (vt, 0, -vn), d=self.D))
            out.append(Parcel((0.06, 0.02 + 0.02 * k, self.H - r - vn * 0.5 * dt), (vt, 0, vn),
                              d=self.D))
        return out

    def test_bounceOffSymmetryPatches(self):
        e, f = 0.8, 0.25
        case = self.slab("slab", {"zSymmetry0": {"e": 1, "mu": 0},
                                  "zSymmetry1": {"e": e, "mu": f}})
        parcels = self.parcels()
        out = case.run(parcels)[self.DT]
        r, v, dt = self.D / 2, 2.0, self.DT
        tan_c = 3.5 * f * (1 + e)
        for k, deg in enumerate((10, 30, 60)):
            th = math.radians(deg)
            vt, vn = v * math.sin(th), v * math.cos(th)
            front, back = out[2 * k], out[2 * k + 1]
            # mirror: reflected normal velocity, the rest untouched, the
            # sphere surface (not the centre) touched the plane
            self.assertVecClose(front.U, (vt, 0, vn), 1e-12, "front U %d" % deg)
            self.assertVecClose(front.omega, (0, 0, 0), 1e-12, "front omega")
            self.assertAlmostEqual(front.x[2], r + vn * 0.5 * dt, delta=1e-12)
            # the back with friction: closed forms (n = +z, the sphere moves +x)
            self.assertAlmostEqual(back.U[2] / (-e * vn), 1, delta=1e-9, msg=deg)
            if math.tan(th) < tan_c:
                self.assertAlmostEqual(back.U[0] / vt, 5 / 7, delta=1e-9, msg=deg)
                self.assertAlmostEqual(abs(back.omega[1]) * r / vt, 5 / 7, delta=1e-9, msg=deg)
            else:
                self.assertAlmostEqual(back.U[0] / vt, 1 - f * (1 + e) / math.tan(th), delta=1e-9,
                                       msg=deg)
            self.assertAlmostEqual(back.x[2], self.H - r - e * vn * 0.5 * dt, delta=1e-12)
        self.assertEqual(read_collisions(case)[-1]["sumWall"], 6)   # wall collisions
        self.assertIn("trajectory wall patch zSymmetry0", case.log)
        self.assertIn("trajectory wall patch zSymmetry1", case.log)

    def test_regexRunsDecomposedAsSerially(self):
        """walls { ".*" {..} } selects the wall and symmetry patches, not the
        processor patches: the same dictionary runs on 2 ranks, same states."""
        walls = {'".*"': {"e": 0.8, "mu": 0.25}}
        serial = self.slab("regexSerial", walls).run(self.parcels())[self.DT]
        case = self.slab("regexParallel", walls)
        parallel = case.run(self.parcels(), nProcs=2)[self.DT]
        self.assertEqual(len(parallel), len(serial))
        for a, b in zip(serial, parallel):
            self.assertVecClose(a.x, b.x, 1e-10, "x")
            self.assertVecClose(a.U, b.U, 1e-10, "U")
        for p in serial:
            self.assertLess(abs(p.U[2]), 2.0)   # every one bounced
        for name in ("walls", "zSymmetry0", "zSymmetry1"):
            self.assertIn("trajectory wall patch " + name, case.log)


if __name__ == "__main__":
    unittest.main()
