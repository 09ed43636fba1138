"""Parcels of several particles (nParticle != 1) through the real solver
(icoUncoupledKinematicParcelFoam, fluid at rest, no fluid forces).

ParcelCooling: a homogeneous cooling gas carried by parcels of 8 particles
(parcels equivalentVolume, d_p = 2 d) against the exact event-driven run of
the single particles (applications/reference/hardSphereReference): the
granular temperature per unit mass, <v^2>, at every output time.

  Tolerance. Both gases start from the same T0 (the parcels' velocities are
  rescaled to it) and follow Haff's law T0/T = u^2, u = 1 + t/tau, only up to
  the noise of a finite gas: each collision advances u by a random amount
  (the energy it dissipates is proportional to the square of the normal
  approach speed, which over the collisions of a Maxwellian gas is Rayleigh
  distributed: its square is exponential, relative spread 1), so after C
  collisions u - 1 has the relative spread sqrt(2/C) (count and size of the
  increments), and T = T0/u^2 the relative spread
      sigma_T/T = 2 (u - 1)/u sqrt(2/C).
  The two runs are independent gases: sigma^2 = sigma_parcels^2 +
  sigma_particles^2 with the collisions each has counted up to t (the
  parcels' gas has ~16 times fewer: 8 times fewer bodies, each colliding
  half as often). Every output time must agree within 3 sigma (+1e-9).
  (Besides the noise the coarse gas cools a little slower, by an amount
  set by the box in units of d_p, likely the walls, which exclude more of
  a coarse sphere's partners: at this L = 17.4 d_p,
  applications/studies/parcels.py measures +4 +- 1 % at the end over 3
  seeds (4096 particles), inside 3 sigma = 8.8 %; this test's gas
  measures +1.2 %. It grows in smaller boxes: +12 % at L = 13 d_p.)
  With scaleRestitution false the coarse gas cools d_p/d = 2 times too
  slowly (Haff's 1/tau is proportional to (1 - e^2)/d): the test asserts
  that it is off by more than 3 sigma at the end, by the amount Haff's law
  predicts within 3 sigma.

ParcelMomentum: parcels of unequal, non-integer nParticle (0.3 .. 30) in a
periodic box with friction and spin: total momentum sum n m U conserved to
round-off, kinetic energy never rises, the log names the treatment and the
extremes of d_p/d; the same with `parcels particle`.

ParcelWalls: the wall impacts of parcels are those of their particles: the
same rebound (velocity, spin, position at the particles' radius) as single
particles, impact and erosion fields nParticle times the particles'.
"""

import math
import os
import random
import re
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
sys.path.insert(0, os.path.join(ROOT, "applications", "scripts"))

from trajectoryCase import BoxCase, Parcel, set_nParticle, read_patch_values  # noqa: E402
from collisionsDat import read_collisions  # noqa: E402

WORK = os.environ.get("TC_TEST_WORK", os.path.join(tempfile.gettempdir(), "trajectoryCollisionTests"))
REFERENCE = os.environ.get(
    "TC_REFERENCE", os.path.join(ROOT, "build", "applications", "reference", "hardSphereReference"))
D, RHO = 0.001, 2500.0


# ------------------------------------------------------------- the gas ----
def lattice(rng, n, L, spacing, jitter):
    counts = int(L // spacing)
    sites = [(i, j, k) for i in range(counts) for j in range(counts) for k in range(counts)]
    assert len(sites) >= n
    rng.shuffle(sites)
    return [tuple((s[c] + 0.5) * spacing + rng.uniform(-jitter, jitter) for c in range(3))
            for s in sites[:n]]


def maxwellian_gas(rng, n, sigma, T0=None):
    """n Gaussian velocities, drift removed, rescaled to <v^2> = T0 if given."""
    U = [[rng.gauss(0, sigma) for _ in range(3)] for _ in range(n)]
    mean = [sum(u[c] for u in U) / n for c in range(3)]
    U = [[u[c] - mean[c] for c in range(3)] for u in U]
    if T0 is not None:
        s = math.sqrt(T0 / (sum(sum(x * x for x in u) for u in U) / n))
        U = [[s * x for x in u] for u in U]
    return [tuple(u) for u in U]


def cooling_scene(nParticles, nPerParcel, seed, nu=0.05, T0=None):
    """(parcels, L): nParticles particles of D at solid fraction nu, carried
    by nParticles/nPerParcel parcels (d_p = D nPerParcel^(1/3))."""
    n = nParticles // nPerParcel
    L = (nParticles * math.pi / 6 * D ** 3 / nu) ** (1 / 3)
    rng = random.Random(seed)
    dp = D * nPerParcel ** (1 / 3)
    spacing = L / math.ceil(n ** (1 / 3) + 0.5)
    assert spacing - 0.2 * D > dp
    xs = lattice(rng, n, L, spacing, 0.1 * D)
    Us = maxwellian_gas(rng, n, 1 / math.sqrt(3), T0)
    return [Parcel(x, u, d=D, rho=RHO) for x, u in zip(xs, Us)], L


def meanSquare(parcels):
    return sum(sum(c * c for c in p.U) for p in parcels) / len(parcels)


def run_reference(path, parcels, L, e, times):
    os.makedirs(path, exist_ok=True)
    with open(os.path.join(path, "scene.dat"), "w") as f:
        for p in parcels:
            f.write(" ".join(repr(c) for c in p.x + p.U + p.omega + (p.d, p.rho)) + "\n")
    args = [REFERENCE, "-scene", "scene.dat", "-box", repr(L), repr(L), repr(L), "-e", repr(e),
            "-mu", "0", "-wallE", "1", "-wallMu", "0", "-times"] + ["%r" % t for t in times] + [
            "-out", "states.dat", "-counts", "counts.dat"]
    subprocess.run(args, cwd=path, check=True, capture_output=True)
    T, C = {}, {}
    sums = {}
    with open(os.path.join(path, "states.dat")) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            v = [float(x) for x in line.split()]
            s = sums.setdefault(v[0], [0.0, 0])
            s[0] += v[6] ** 2 + v[7] ** 2 + v[8] ** 2
            s[1] += 1
    with open(os.path.join(path, "counts.dat")) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            v = line.split()
            C[float(v[0])] = float(v[1])
    for t, (s, k) in sums.items():
        T[t] = s / k
    return T, C


def nearest(d, t):
    return d[min(d, key=lambda x: abs(x - t))]


class ParcelCooling(unittest.TestCase):
    N, PER, E, NOUT = 4000, 8, 0.9, 10

    @classmethod
    def setUpClass(cls):
        if not os.path.exists(REFERENCE):
            raise unittest.SkipTest("no reference solver (./Allwmake)")
        particles, L = cooling_scene(cls.N, 1, seed=11)
        cls.T0 = meanSquare(particles)
        parcels, Lp = cooling_scene(cls.N, cls.PER, seed=12, T0=cls.T0)
        assert abs(Lp - L) < 1e-15
        # Haff (doc/theory.md, "Closed forms the tests use"), for the output times only
        nu = cls.N * math.pi / 6 * D ** 3 / L ** 3
        g0 = (1 - nu / 2) / (1 - nu) ** 3
        tau = math.sqrt(math.pi) * D / (4 * (1 - cls.E ** 2) * nu * g0 * math.sqrt(cls.T0 / 3))
        cls.tEnd = round(1.5 * tau, 4)
        cls.times = [cls.tEnd * k / cls.NOUT for k in range(cls.NOUT + 1)]
        cls.Tref, cls.Cref = run_reference(os.path.join(WORK, "ParcelCooling_reference"),
                                           particles, L, cls.E, cls.times)
        cls.runs = {}
        for scale in (True, False):
            dt = cls.tEnd / cls.NOUT / 2
            case = BoxCase(os.path.join(WORK, "ParcelCooling_scale%s" % scale),
                           size=(L, L, L), cells=(4, 4, 4), deltaT=dt, endTime=cls.tEnd,
                           writeInterval=2,
                           coeffs={"e": cls.E, "mu": 0, "scaleRestitution": scale,
                                   "walls": {"walls": {"e": 1, "mu": 0}}})
            case.write(parcels)
            case.prepare()
            set_nParticle(case, [float(cls.PER)] * len(parcels))
            case.solve()
            states = case.states()
            rows = read_collisions(case)
            C = {0.0: 0.0}
            C.update({r["time"]: r["sumPair"] for r in rows})
            cls.runs[scale] = (case, {t: meanSquare(ps) for t, ps in states.items()}, C)

    def sigma(self, t, C):
        u = math.sqrt(self.T0 / nearest(self.Tref, t))
        cp, cr = nearest(C, t), nearest(self.Cref, t)
        if t == 0:
            return 0.0
        return 2 * (u - 1) / u * math.sqrt(2 / cp + 2 / cr)

    def test_logNamesTreatment(self):
        log = self.runs[True][0].log
        self.assertIn("trajectory parcels: equivalentVolume", log)
        self.assertIn("restitution scaled", log)
        m = re.search(r"d_p/d of the cloud from (\S+) to (\S+)", log)
        self.assertIsNotNone(m, "no d_p/d line in the log")
        self.assertAlmostEqual(float(m.group(1)), 2, delta=1e-9)
        self.assertAlmostEqual(float(m.group(2)), 2, delta=1e-9)
        self.assertIn("restitution unscaled", self.runs[False][0].log)

    def test_scaledTemperatureHistory(self):
        case, T, C = self.runs[True]
        print("\nRESULT parcels of %d, scaleRestitution true: t, T/Tref - 1, 3 sigma" % self.PER)
        for t in self.times:
            dev = nearest(T, t) / nearest(self.Tref, t) - 1
            tol = 3 * self.sigma(t, C)
            print("RESULT   %.4g %+.4f %.4f" % (t, dev, tol))
            self.assertLessEqual(abs(dev), tol + 1e-9, "t = %g" % t)
        # the gas cooled: not a test that cannot fail
        self.assertLess(nearest(self.Tref, self.tEnd) / self.T0, 0.3)

    def test_unscaledFarOff(self):
        case, T, C = self.runs[False]
        t = self.tEnd
        dev = nearest(T, t) / nearest(self.Tref, t) - 1
        tol = 3 * self.sigma(t, C)
        # Haff: the coarse gas's tau is d_p/d = 2 times the particles'
        u = math.sqrt(self.T0 / nearest(self.Tref, t))
        predicted = (u / (1 + (u - 1) / 2)) ** 2 - 1
        print("\nRESULT scaleRestitution false at t = %g: T/Tref - 1 = %+.3f (3 sigma %.3f,"
              " Haff with tau x 2: %+.3f)" % (t, dev, tol, predicted))
        self.assertGreater(dev, tol)
        self.assertLess(abs(dev - predicted), 3 * self.sigma(t, C) * (1 + predicted) + 0.05 * predicted)


# ------------------------------------------------------------ momentum ----
class ParcelMomentum(unittest.TestCase):
    """Unequal, non-integer nParticle in a periodic box with friction and
    spin: momentum sum n m U is conserved to round-off (1e-12 of sum n m |U|:
    ASCII with 17 digits and ~1e3 collisions), the kinetic energy
    (translation and spin, per parcel n m) never rises."""

    def run_case(self, name, coeffs, values, parcels, L, nProcs=1):
        case = BoxCase(os.path.join(WORK, "ParcelMomentum_" + name), size=(L, L, L),
                       cells=(4, 4, 4), deltaT=2e-3, endTime=4e-2, writeInterval=5,
                       periodic="xyz", coeffs=coeffs)
        case.write(parcels)
        case.prepare()
        set_nParticle(case, values)
        if nProcs > 1:
            case.solveParallel(nProcs)
        else:
            case.solve()
        return case, case.states()

    def check(self, case, states, values):
        times = sorted(states)
        m = RHO * math.pi / 6 * D ** 3
        def momentum(ps):
            return [sum(n * m * p.U[c] for n, p in zip(values, ps)) for c in range(3)]
        scale = sum(n * m * math.sqrt(sum(x * x for x in p.U))
                    for n, p in zip(values, states[times[0]]))
        P0 = momentum(states[times[0]])
        energies = []
        for t in times:
            ps = states[t]
            self.assertEqual(len(ps), len(values))
            P = momentum(ps)
            for c in range(3):
                self.assertLess(abs(P[c] - P0[c]), 1e-12 * scale, "t %g" % t)
            energies.append(sum(n * m * (0.5 * sum(x * x for x in p.U)
                                         + 0.5 * 0.1 * D * D * sum(w * w for w in p.omega))
                                for n, p in zip(values, ps)))
        for a, b in zip(energies, energies[1:]):
            self.assertLessEqual(b, a * (1 + 1e-12))
        rows = read_collisions(case)
        self.assertGreater(rows[-1]["sumPair"], 200)     # pair collisions happened
        self.assertLess(energies[-1], 0.9 * energies[0])

    def test_unequalParcels(self):
        rng = random.Random(5)
        n = 300
        L = 0.03
        values = [rng.uniform(0.3, 30) for _ in range(n)]
        values[0], values[1] = 0.3, 30.0
        xs = lattice(rng, n, L, L / 7.001, 0.1 * D)
        parcels = [Parcel(x, u, omega=(rng.gauss(0, 100), rng.gauss(0, 100), 0), d=D, rho=RHO)
                   for x, u in zip(xs, maxwellian_gas(rng, n, 0.5))]
        for name, coeffs in (("equivalentVolume", {"e": 0.8, "mu": 0.3}),
                             ("particle", {"e": 0.8, "mu": 0.3, "parcels": "particle"})):
            case, states = self.run_case(name, coeffs, values, parcels, L)
            self.check(case, states, values)
            m = re.search(r"d_p/d of the cloud from (\S+) to (\S+)", case.log)
            self.assertIsNotNone(m)
            lo, hi = (0.3 ** (1 / 3), 30 ** (1 / 3)) if name == "equivalentVolume" else (1, 1)
            self.assertAlmostEqual(float(m.group(1)), lo, delta=1e-5)
            self.assertAlmostEqual(float(m.group(2)), hi, delta=1e-5)
            self.assertIn("trajectory parcels: " + name, case.log)
            if name == "equivalentVolume":
                serial = states
        # 2 ranks: the serial states at the first written time (5 steps; 1e-10
        # relative to 1 m, m/s, rad/s: the track across processor and cyclic
        # boundaries rounds off, and later the gas's chaos amplifies it), and
        # the same conservation laws to the end
        case, states = self.run_case("parallel", {"e": 0.8, "mu": 0.3}, values, parcels, L, 2)
        self.check(case, states, values)
        t = sorted(serial)[1]
        for p, q in zip(serial[t], states[t]):
            self.assertEqual((p.origProc, p.origId), (q.origProc, q.origId))
            for a, b in zip(p.x + p.U + p.omega, q.x + q.U + q.omega):
                self.assertAlmostEqual(a, b, delta=1e-10 * max(1, abs(a)),
                                       msg="t %g parcel %d" % (t, p.origId))

# --------------------------------------------------------------- walls ----
class ParcelWalls(unittest.TestCase):
    """Parcels hitting the floor at 5..85 degrees (as WallAngles): the
    rebound is that of single particles (1e-12), the impact and erosion
    fields sum n_i times the particles' (1e-9)."""

    def run_case(self, name, values):
        dt, v, r = 1e-4, 2.0, 0.001
        angles = list(range(5, 90, 5))
        parcels = []
        for k, deg in enumerate(angles):
            th = math.radians(deg)
            vt, vn = v * math.sin(th), v * math.cos(th)
            parcels.append(Parcel((0.01, 0.005 + 0.005 * k, r + vn * 0.5 * dt), (vt, 0, -vn), d=2 * r))
        case = BoxCase(os.path.join(WORK, "ParcelWalls_" + name), deltaT=dt, endTime=dt,
                       coeffs={"e": 0.5, "mu": 0.1, "walls": {"walls": {"e": 0.8, "mu": 0.25}},
                               "erosion": {"patches": ["walls"], "models": ["finnie", "oka", "ecrc"]}})
        case.write(parcels)
        case.prepare()
        set_nParticle(case, values)
        case.solve()
        fields = {f: sum(read_patch_values(case.path, dt, "kinematicCloud" + f, "walls"))
                  for f in ("Impacts", "ErosionFinnie", "ErosionOka", "ErosionECRC")}
        return case.states()[dt], fields, len(angles)

    def test_impactsScale(self):
        n = 17
        ones, fields1, _ = self.run_case("single", [1.0] * n)
        values = [1 + 0.37 * k for k in range(n)]
        out, fields, _ = self.run_case("parcels", values)
        for p1, p in zip(ones, out):
            for a, b in zip(p1.U + p1.omega + p1.x, p.U + p.omega + p.x):
                self.assertAlmostEqual(a, b, delta=1e-12 * (1 + abs(a)))
        self.assertAlmostEqual(fields1["Impacts"], n, delta=1e-9)
        self.assertAlmostEqual(fields["Impacts"] / sum(values), 1, delta=1e-9)
        # erosion against the independent formulas of WallAngles, each
        # parcel's impact weighted by its n (particle diameter d, mass n m)
        expected = {"ErosionFinnie": 0.0, "ErosionOka": 0.0, "ErosionECRC": 0.0}
        v, d = 2.0, 0.002
        m1 = RHO * math.pi / 6 * d ** 3
        for k, nk in enumerate(values):
            a_ = math.radians(90 - 5 * (k + 1))     # from the surface
            m, U = nk * m1, v
            coeff = m * U * U / (2.7e9 * 2 * 2)
            expected["ErosionFinnie"] += \
                coeff * (math.sin(2 * a_) - 3 * math.sin(a_) ** 2) if math.tan(a_) < 1 / 3 \
                else coeff * 2 * math.cos(a_) ** 2 / 6
            s_ = math.sin(a_)
            expected["ErosionOka"] += m * 6.154e-4 * (U / 104) ** 2.35 * (d / 326e-6) ** 0.19 \
                * s_ ** 0.8 * (1 + 1.8 * (1 - s_)) ** 1.3
            F = 5.40 * a_ - 10.11 * a_ ** 2 + 10.93 * a_ ** 3 - 6.33 * a_ ** 4 + 1.42 * a_ ** 5
            expected["ErosionECRC"] += m * 2.17e-7 * 120 ** -0.59 * 0.2 * U ** 2.41 * F
        for key, value in expected.items():
            self.assertAlmostEqual(fields[key] / value, 1, delta=1e-9, msg=key)


if __name__ == "__main__":
    unittest.main()
