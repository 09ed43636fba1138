"""Stiff and extreme cases through the real solver (issue: stability suite).

Each test asserts numbers; the figures it measures are printed on one line
starting with 'RESULT' so that tests/solver/stabilityTable.py can collect
them into the table of doc/stability/stability.md.
"""

import math
import os
import random
import re
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "applications", "scripts"))
sys.path.insert(0, HERE)

from vectors import add, dot, mul, norm, sub  # noqa: E402
from trajectoryCase import BoxCase, Parcel  # noqa: E402
from collisionsDat import read_collisions  # noqa: E402

WORK = os.environ.get("TC_TEST_WORK", os.path.join(tempfile.gettempdir(), "trajectoryCollisionTests"))




def energy(parcels, g=(0, 0, 0), rotation=True):
    """Kinetic (translation + rotation) plus potential energy."""
    E = 0.0
    for p in parcels:
        m = p.mass
        E += 0.5 * m * dot(p.U, p.U) - m * dot(g, p.x)
        if rotation:
            E += 0.5 * 0.1 * m * p.d ** 2 * dot(p.omega, p.omega)
    return E


def momentum(parcels):
    P = (0.0, 0.0, 0.0)
    for p in parcels:
        P = add(P, mul(p.mass, p.U))
    return P


def maxOverlap(parcels):
    """Largest pair overlap relative to the smaller radius (brute force)."""
    worst = 0.0
    for i, a in enumerate(parcels):
        for b in parcels[i + 1:]:
            R = 0.5 * (a.d + b.d)
            dist = norm(sub(a.x, b.x))
            if dist < R:
                worst = max(worst, (R - dist) / (0.5 * min(a.d, b.d)))
    return worst


def guardCounts(rows):
    """Steps whose resting-contact solution the energy guard redid by
    plain Gauss-Seidel, or gave back to the collisions."""
    return {"resting_redone": int(sum(row["redone"] for row in rows)),
            "resting_unsolved": int(sum(row["unsolved"] for row in rows))}


def result(name, **figures):
    def fmt(v):
        return "%.3g" % v if isinstance(v, float) else str(v)
    print("RESULT %s %s" % (name, " ".join("%s=%s" % (k, fmt(v)) for k, v in figures.items())))
    sys.stdout.flush()


class Stability(unittest.TestCase):
    def case(self, name, **kw):
        return BoxCase(os.path.join(WORK, "Stability_" + name), **kw)

    def assertFiniteStates(self, states):
        for t, parcels in states.items():
            for p in parcels:
                for v in p.x + p.U + p.omega:
                    self.assertTrue(math.isfinite(v), "non-finite state at t=%g" % t)


class RestingContact(Stability):
    """A sphere with e = 0.9 dropped on the floor under gravity, 1 s."""

    def test_comesToRest(self):
        r, dt, g = 0.001, 1e-4, 9.81
        case = self.case("resting", deltaT=dt, endTime=1.0, writeInterval=100,
                         g=(0, 0, -g), forces=["gravity"],
                         coeffs={"e": 0.9, "mu": 0.3, "walls": {"walls": {"e": 0.9, "mu": 0.3}}})
        z0 = 0.006
        states = case.run([Parcel((0.05, 0.05, z0), (0, 0, 0), d=2 * r)])
        self.assertFiniteStates(states)
        zs = [states[t][0].x[2] for t in sorted(states)]
        last = states[max(states)][0]
        rows = read_collisions(case)
        maxEvents = max(row["maxEvents"] for row in rows)
        lowest = min(zs)
        result("resting", centre_error_over_r=abs(last.x[2] - r) / r,
               lowest_over_r=lowest / r, speed=norm(last.U), max_events_per_step=int(maxEvents),
               **guardCounts(rows))
        self.assertLess(abs(last.x[2] - r), 1e-3 * r)
        self.assertGreater(lowest, r * (1 - 1e-3))   # never below the floor
        # at rest: within the velocity gravity gives in one step
        self.assertLess(norm(last.U), 2 * g * dt)
        # events per step: no more than the exact series has impacts in
        # one step (several at its end), and one more to settle
        a = g * (1 - 1.2 / 2500.0)
        u, t, impacts = math.sqrt(2 * a * (z0 - r)), math.sqrt(2 * (z0 - r) / a), []
        while u > 1e-9:
            impacts.append(t)
            u *= 0.9
            t += 2 * u / a
        perStep = {}
        for ti in impacts:
            perStep[int(ti / dt)] = perStep.get(int(ti / dt), 0) + 1
        self.assertLessEqual(maxEvents, max(perStep.values()) + 1)
        self.assertEqual(rows[-1]["wallOverlaps"], 0)   # no wall overlap at the end


class BounceSeries(Stability):
    """A sphere dropped on the floor under gravity (with buoyancy), walls
    handled by the model: the exact bounce series. The drop makes the first
    bounce last 8 steps, so that later bounces fall anywhere in the steps,
    several in one step, down to the series' end at
        T = u0/g + 2 e u0/(g (1 - e)).
    Checked at every written time (every 4 steps):
      - free fall before the first impact: the exact parabola (position
        to 1e-14 of itself, about 50 ulps; velocity to 1e-12 u0);
      - the rebound speed of the current flight, sqrt(w^2 + 2 g (z - r)),
        is u0 e^n with n the exact number of impacts so far (1e-9
        relative), while the series has more than two steps to go; at the
        smallest steps the late flights are only nanometres high, and the
        round-off of the centre's position (1e-14 z) enters the speed as
        g 1e-14 z/u^2, which is added to the tolerance;
      - kinetic plus potential energy never rises (1e-12 of u0^2/2 per
        unit mass, plus g 1e-14 z: round-off of the written states);
      - at rest (centre at r within 1e-3 r, speed below 1e-3 u0) from a
        time within one first-bounce period 2 u0/g of T, and never below
        the floor (round-off of the position, 1e-12 r)."""

    R = 0.001
    STEPS_PER_BOUNCE = 8
    WRITE = 4

    def series(self, e, dt):
        g0 = 9.81
        g = g0 * (1 - 1.2 / 2500.0)           # buoyancy in the air at rest
        r = self.R
        u0 = 0.5 * self.STEPS_PER_BOUNCE * g * dt
        h = u0 * u0 / (2 * g)
        tFall = u0 / g
        T = tFall + (2 * e * u0 / (g * (1 - e)) if e > 0 else 0.0)
        steps = int(math.ceil(T / dt)) + 10 * self.WRITE
        steps += -steps % self.WRITE
        name = "bounce_e%g_dt%g" % (e, dt)
        case = self.case(name, size=(0.02, 0.02, 0.02), cells=(1, 1, 1), deltaT=dt,
                         endTime=steps * dt, writeInterval=self.WRITE,
                         g=(0, 0, -g0), forces=["gravity"],
                         coeffs={"e": 0.9, "mu": 0.3,
                                 "walls": {"walls": {"e": e, "mu": 0.3}}})
        states = case.run([Parcel((0.01, 0.01, r + h), (0, 0, 0), d=2 * r)])
        self.assertFiniteStates(states)

        # exact impact times and rebound speeds
        impacts, speeds = [tFall], [u0 * e]
        while e > 0 and speeds[-1] > 1e-12 * u0:
            impacts.append(impacts[-1] + 2 * speeds[-1] / g)
            speeds.append(speeds[-1] * e)

        times = sorted(states)
        worstFall = worstRebound = worstRise = 0.0
        lowest = float("inf")
        restFrom = None
        E0 = 0.5 * u0 * u0
        previousE = None
        for t in times:
            p = states[t][0]
            z, w = p.x[2], p.U[2]
            lowest = min(lowest, z)
            E = 0.5 * dot(p.U, p.U) + g * (z - r)
            roundOff = g * 1e-14 * z
            if previousE is not None:
                worstRise = max(worstRise, (E - previousE - roundOff) / E0)
            previousE = E
            if t < tFall:
                # in units of the tolerance: 1e-14 z and 1e-12 u0
                worstFall = max(worstFall, abs(z - (r + h - 0.5 * g * t * t)) / (1e-14 * z),
                                abs(w + g * t) / (1e-12 * u0))
            else:
                n = sum(1 for ti in impacts if ti <= t)
                near = min(abs(t - ti) for ti in impacts)
                remaining = T - t
                if e > 0 and near > 1e-6 * dt and remaining > 2 * dt and n <= len(speeds):
                    u = math.sqrt(max(w * w + 2 * g * (z - r), 0.0))
                    exact = speeds[n - 1]
                    # in units of the tolerance: 1e-9 plus the round-off
                    worstRebound = max(worstRebound, abs(u / exact - 1)
                                       / (1e-9 + 1e-14 * g * z / (exact * exact)))
            still = abs(z - r) <= 1e-3 * r and norm(p.U) <= 1e-3 * u0
            if still and restFrom is None:
                restFrom = t
            elif not still:
                restFrom = None
        period = 2 * u0 / g
        self.assertIsNotNone(restFrom, "%s: not at rest at the end" % name)
        restError = (restFrom - T) / period
        result(name, rest_minus_exact_over_period=restError,
               rebound_error_over_tolerance=worstRebound,
               free_fall_error_over_tolerance=worstFall, energy_rise=max(worstRise, 0.0),
               lowest_minus_r_over_r=(lowest - r) / r)
        self.assertLessEqual(worstFall, 1, name)
        self.assertLessEqual(worstRebound, 1, name)
        self.assertLess(worstRise, 1e-12, name)
        self.assertLessEqual(abs(restError), 1.0, name)
        self.assertGreaterEqual(lowest, r * (1 - 1e-12), name)

    def test_steps(self):
        for dt in (1e-5, 1e-4, 1e-3, 1e-2):
            for e in (0.0, 0.5, 0.9, 0.99):
                with self.subTest(e=e, dt=dt):
                    self.series(e, dt)


class InelasticCollapse(Stability):
    """Three spheres in a row, e = 0.05 < 7 - 4 sqrt(3): bounded events,
    no NaN, no overlap left, kinetic energy never rises, guard counted."""

    def test_threeInARow(self):
        r, dt, v = 0.001, 1e-4, 1.0
        parcels = [Parcel((0.05 - 2 * r - 1e-6, 0.05, 0.05), (v, 0, 0), d=2 * r),
                   Parcel((0.05, 0.05, 0.05), (0, 0, 0), d=2 * r),
                   Parcel((0.05 + 2 * r + 1.3e-6, 0.05, 0.05), (-v, 0, 0), d=2 * r)]
        case = self.case("three", deltaT=dt, endTime=5 * dt,
                         coeffs={"e": 0.05, "mu": 0.0, "maxEventsPerParcel": 200,
                                 "contactDuration": 1e-9})
        states = case.run(parcels)
        self.assertFiniteStates(states)
        rows = read_collisions(case)
        times = sorted(states)
        E = [energy(states[t]) for t in times]
        for a, b in zip(E, E[1:]):
            self.assertLessEqual(b, a * (1 + 1e-12))
        worst = max(maxOverlap(states[t]) for t in times[1:])
        self.assertLess(worst, 1e-6)
        capped = sum(row["capped"] for row in rows)
        tc = sum(row["tc"] for row in rows)
        self.assertGreater(tc, 0)                       # the guard acted ...
        self.assertLessEqual(max(row["maxEvents"] for row in rows), 200)   # ... bounded
        result("collapse3", max_events_per_step=int(max(row["maxEvents"] for row in rows)),
               capped=int(capped), tc=int(tc), max_overlap_over_r=worst)

    def test_columnSettling(self):
        """20 spheres in a column falling on the floor of a square tube
        (2.04 r wide, so that the column cannot topple), e = 0.5."""
        r, dt, g = 0.001, 1e-4, 9.81
        w = 2.04 * r
        parcels = [Parcel((w / 2, w / 2, r + 1e-4 + k * (2 * r + 1e-4)), (0, 0, 0), d=2 * r)
                   for k in range(20)]
        case = self.case("column", size=(w, w, 0.05), cells=(1, 1, 25),
                         deltaT=dt, endTime=0.3, writeInterval=50,
                         g=(0, 0, -g), forces=["gravity"],
                         coeffs={"e": 0.5, "mu": 0.3, "walls": {"walls": {"e": 0.5, "mu": 0.3}},
                                 "maxEventsPerParcel": 1000, "contactDuration": 1e-7})
        states = case.run(parcels)
        self.assertFiniteStates(states)
        rows = read_collisions(case)
        times = sorted(states)
        E = [energy(states[t], g=(0, 0, -g)) for t in times]
        # mechanical energy never rises beyond the O(g dt) of the explicit
        # integration of gravity within a step (m g dt^2 per step)
        m = parcels[0].mass
        for a, b in zip(E, E[1:]):
            self.assertLessEqual(b, a + 20 * m * g * g * dt * dt * 50)
        worst = max(maxOverlap(states[t]) for t in times[1:])
        # no overlap beyond what a knock left to the next step's resting
        # solution may leave (restingOverlap, default 1e-3 r)
        self.assertLess(worst, 1e-3)
        maxEvents = max(row["maxEvents"] for row in rows)
        self.assertLessEqual(maxEvents, 1000)
        top = max(p.x[2] for p in states[times[-1]])
        result("column20", max_events_per_step=int(maxEvents), capped=int(sum(r_["capped"] for r_ in rows)),
               tc=int(sum(r_["tc"] for r_ in rows)), max_overlap_over_r=worst,
               top_height_over_stack=top / (r + 19 * 2 * r), **guardCounts(rows))
        # settled: the stack is 20 diameters high, within overlaps
        self.assertAlmostEqual(top / (r + 19 * 2 * r), 1, delta=1e-3)


class ExtremeParameters(Stability):
    """Finite results, momentum conserved, kinetic energy never rising, and
    each pair set on its course colliding exactly once (20 pairs, far from
    each other and from the walls; they meet at half a step, after which
    they separate, or move together when plastic). e = 1 with mu = 0 keeps
    the energy and leaves every spin as it was. (The diameter ratio 100 puts
    the large spheres of neighbouring pairs into each other: many
    collisions, counted, not set.)"""

    def run_scene(self, name, e, mu, rho2, d2, speed, dt, pairsExpected=20):
        rnd = random.Random(5)
        parcels = []
        # pairs on collision courses in the middle of a large box, far from walls
        for k in range(20):
            c = (0.2 + 0.02 * (k % 5), 0.2 + 0.02 * (k // 5), 0.25)
            n = (rnd.uniform(-1, 1), rnd.uniform(-1, 1), rnd.uniform(-1, 1))
            n = mul(1 / norm(n), n)
            d1 = 0.001
            sep = 0.5 * (d1 + d2) * 1.2
            gapTime = 0.5 * dt
            G = speed
            x1 = sub(c, mul(0.5 * sep + 0.25 * G * gapTime, n))
            x2 = add(c, mul(0.5 * sep + 0.25 * G * gapTime, n))
            off = (rnd.uniform(-0.3, 0.3) * d2, 0, 0)
            parcels.append(Parcel(add(x1, off), mul(0.5 * G, n), omega=(100, -50, 20), d=d1, rho=2500))
            parcels.append(Parcel(x2, mul(-0.5 * G, n), omega=(0, 30, 0), d=d2, rho=rho2))
        case = self.case(name, size=(0.5, 0.5, 0.5), cells=(10, 10, 10), deltaT=dt, endTime=2 * dt,
                         coeffs={"e": e, "mu": mu})
        states = case.run(parcels)
        self.assertFiniteStates(states)
        rows = read_collisions(case)
        self.assertEqual(sum(row["wall"] for row in rows), 0)   # no wall in play
        P0 = momentum(states[0.0])
        scale = sum(p.mass * norm(p.U) for p in states[0.0])
        worst = 0.0
        for t in sorted(states):
            worst = max(worst, norm(sub(momentum(states[t]), P0)) / scale)
        self.assertLess(worst, 1e-9)
        pairs = int(sum(row["pair"] for row in rows))
        if pairsExpected is None:
            self.assertGreater(pairs, 20)
        else:
            self.assertEqual(pairs, pairsExpected)
        E0 = energy(states[0.0])
        rise = max(energy(states[t]) - E0 for t in sorted(states)) / E0
        self.assertLessEqual(rise, 1e-12)
        if e == 1 and mu == 0:
            end = states[max(states)]
            self.assertLess(abs(energy(end) - E0) / E0, 1e-12)
            for a, b in zip(states[0.0], end):
                self.assertEqual(a.omega, b.omega)
        result("extreme_" + name, pairs=pairs, momentum_error=worst, energy_rise=rise)

    def test_elasticFrictionless(self):
        self.run_scene("e1_mu0", 1.0, 0.0, 2500, 0.001, 1.0, 1e-3)

    def test_plasticRough(self):
        self.run_scene("e0_mu10", 0.0, 10.0, 2500, 0.001, 1.0, 1e-3)

    def test_densityRatio1e6(self):
        self.run_scene("rho_ratio_1e6", 0.9, 0.3, 2500e6, 0.001, 1.0, 1e-3)

    def test_diameterRatio100(self):
        self.run_scene("d_ratio_100", 0.9, 0.3, 2500, 0.1, 1.0, 1e-3, pairsExpected=None)

    def test_hundredDiametersPerStep(self):
        # 1e3 m/s closing, dt such that the relative displacement is 100 d
        self.run_scene("fast_1e3", 0.9, 0.3, 2500, 0.001, 1e3, 100 * 0.001 / 1e3)


class Overlaps(Stability):
    """Parcels injected overlapping: approaching pairs collide at once,
    separating ones are left alone; never pushed apart by teleporting."""

    def test_pairHalfOverlapping(self):
        """50% overlap: depth r (centres r apart). An overlapping approaching
        contact gets e_eff = min(1, max(e, depth/(approach dt))): the
        separation speed that clears the overlap within a step, never more
        than the approach speed (no energy added)."""
        r, dt, v, e = 0.001, 1e-4, 0.5, 0.8
        tiny = 1e-4 * r
        parcels = [Parcel((0.03 - 0.5 * r, 0.05, 0.05), (v, 0, 0), d=2 * r),     # approaching
                   Parcel((0.03 + 0.5 * r, 0.05, 0.05), (-v, 0, 0), d=2 * r),
                   Parcel((0.07 - 0.5 * r, 0.05, 0.05), (-v, 0, 0), d=2 * r),    # separating
                   Parcel((0.07 + 0.5 * r, 0.05, 0.05), (v, 0, 0), d=2 * r),
                   Parcel((0.05 - r + tiny / 2, 0.02, 0.05), (v, 0, 0), d=2 * r),  # barely
                   Parcel((0.05 + r - tiny / 2, 0.02, 0.05), (-v, 0, 0), d=2 * r)]
        case = self.case("pair", deltaT=dt, endTime=10 * dt, coeffs={"e": e, "mu": 0.2})
        states = case.run(parcels)
        a, b, c, d, f, g = states[dt]
        clearing = r / (2 * v * dt)                 # depth/(approach dt) = 10
        self.assertGreater(clearing, 1)
        self.assertAlmostEqual(a.U[0], -v, delta=1e-12)          # e_eff = 1
        self.assertAlmostEqual(c.U[0], -v, delta=1e-12)          # left alone
        self.assertAlmostEqual(f.U[0], -e * v, delta=1e-12)      # e exactly
        # no teleporting: the separating pair moved by exactly v dt each
        self.assertAlmostEqual(c.x[0], parcels[2].x[0] - v * dt, delta=1e-12)
        # apart after r/(relative speed) = 1 ms at most
        last = states[max(states)]
        self.assertLess(maxOverlap(last), 1e-12)
        rows = read_collisions(case)
        self.assertEqual(rows[0]["bias"], 1)      # one contact given the bias

    def test_thousandRandom(self):
        rnd = random.Random(11)
        r, dt, L = 0.001, 1e-4, 0.05
        parcels = []
        for _ in range(1000):
            x = tuple(rnd.uniform(2 * r, L - 2 * r) for _ in range(3))
            U = tuple(rnd.gauss(0, 0.3) for _ in range(3))
            parcels.append(Parcel(x, U, d=2 * r))
        case = self.case("thousand", size=(L, L, L), cells=(10, 10, 10), deltaT=dt, endTime=0.02,
                         writeInterval=20,
                         coeffs={"e": 0.9, "mu": 0.3, "walls": {"walls": {"e": 0.9, "mu": 0.3}}})
        states = case.run(parcels)
        self.assertFiniteStates(states)
        times = sorted(states)
        E = [energy(states[t]) for t in times]
        for a, b in zip(E, E[1:]):
            self.assertLessEqual(b, a * (1 + 1e-9))
        vmax0 = max(norm(p.U) for p in states[0.0])
        vmax = max(max(norm(p.U) for p in states[t]) for t in times)
        self.assertLessEqual(vmax, vmax0 * (1 + 1e-9))      # no explosion
        overlaps = [maxOverlap(states[t]) for t in times]
        self.assertGreater(overlaps[0], 0.5)
        # resolved within 0.02 s: the slowest overlapping pairs separate at
        # ~0.1 m/s over an overlap < 2 r = 2 mm
        self.assertLess(overlaps[-1], 1e-6)
        result("overlap1000", initial_max_overlap_over_r=overlaps[0],
               final_max_overlap_over_r=overlaps[-1])


class TimeStepConvergence(Stability):
    """A dilute scene under gravity (120 spheres, 0.5 m/s, walls, 0.02 s)
    at dt, dt/2, dt/4, dt/8 against dt/32: without fluid forces the model
    is exact at any dt (parabolic paths, contacts at their instants), so
    every step size makes the same pair and wall collisions (counted in the
    logs, asserted equal and at least 10 of each) and the end states agree
    to round-off of the positions: RMS difference below 1e-12 of the box
    size (measured 2e-15 to 1e-14 m: the handover's walk of the tracker's
    segments and the gas's collisions amplify the positions' round-off).
    Before the pair prediction took both bodies' velocities at the same
    instant, this scene was off by 2.2e-7 m at dt = 4e-4 s (one sphere
    colliding with a wall, then with another sphere, in one step)."""

    def test_order(self):
        rnd = random.Random(3)
        r, L = 0.001, 0.04
        parcels = []
        while len(parcels) < 120:
            x = tuple(rnd.uniform(3 * r, L - 3 * r) for _ in range(3))
            if all(norm(sub(x, p.x)) > 2.2 * r for p in parcels):
                parcels.append(Parcel(x, tuple(rnd.gauss(0, 0.5) for _ in range(3)), d=2 * r))
        T, dt0 = 0.02, 4e-4
        ends, counts = {}, {}
        for k in (1, 2, 4, 8, 32):
            dt = dt0 / k
            case = self.case("dt%d" % k, size=(L, L, L), cells=(8, 8, 8), deltaT=dt, endTime=T,
                             writeInterval=int(round(T / dt)), g=(0, 0, -9.81), forces=["gravity"],
                             coeffs={"e": 0.9, "mu": 0.3, "walls": {"walls": {"e": 0.9, "mu": 0.3}}})
            states = case.run(parcels)
            ends[k] = states[max(states)]
            counts[k] = (sum(int(x) for x in re.findall(r"trajectory: pair (\d+)", case.log)),
                         sum(int(x) for x in re.findall(r", wall (\d+)", case.log)))
        ref = ends[32]
        # the same collisions at every step size: the same pairs and walls
        print("RESULT dt_convergence_counts %s" % counts)
        self.assertEqual(len(set(counts.values())), 1, counts)
        self.assertGreaterEqual(counts[1][0], 10)
        self.assertGreaterEqual(counts[1][1], 10)
        errors = []
        for k in (1, 2, 4, 8):
            err = math.sqrt(sum(dot(sub(a.x, b.x), sub(a.x, b.x)) for a, b in zip(ends[k], ref)) / len(ref))
            errors.append(err)
        result("dt_convergence", rms_end_position_difference_over_d=",".join(
            "%.2g" % (e / (2 * r)) for e in errors))
        for err in errors:
            self.assertLess(err, 1e-12 * L)     # the same path at every dt


if __name__ == "__main__":
    unittest.main()
