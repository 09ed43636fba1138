"""Published data asserted through the solver (CTest label validation).

Kharaz, Gorham & Salman (2001): rebound angles of the contact point of 5 mm
alumina spheres on glass at 3.9 m/s (e = 0.98, mu = 0.092 as measured
there), at eleven impact angles, against the model through
icoUncoupledKinematicParcelFoam, with the seed's closure (no beta0) and
with beta0 fitted to the points. The reference is the experiment (the
digitised points of applications/studies/reboundAngles.py, which also runs
the cases); the bounds are stated from the measurement:
- above the critical angle (tan theta_c = (7/2) mu (1 + e), 32.5 deg) both
  closures slide, and every rebound angle lies within 3 deg of the
  measured one (the scatter of the measured series about a smooth curve is
  about 2 deg);
- below it the seed's closure ends rolling (rebound angle 0), which the
  experiment contradicts (negative angles: the contact point rebounds
  backwards); with beta0 fitted the rebound angles of the three points
  between 9 and 31 deg are negative as measured, and the RMS deviation
  over all eleven points falls below 2 deg (from 2.9 without beta0).
"""

import math
import os
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "applications", "studies"))
sys.path.insert(0, os.path.join(HERE, "..", "..", "applications", "scripts"))
import reboundAngles as kharaz  # noqa: E402

WORK = os.environ.get("TC_TEST_WORK", tempfile.mkdtemp(prefix="trajectoryValidation"))


def rms(model):
    return math.sqrt(sum((m - r) ** 2 for (_, r), m in zip(kharaz.EXPERIMENT, model))
                     / len(model))


class KharazReboundAngles(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        work = os.path.join(WORK, "KharazReboundAngles")
        cls.beta0 = kharaz.fitBeta0()
        cls.seed = kharaz.solverAngles(work, "seed", None)
        cls.walton = kharaz.solverAngles(work, "beta0", cls.beta0)
        critical = math.degrees(math.atan(3.5 * kharaz.MU * (1 + kharaz.E)))
        cls.sliding = [k for k, (a, _) in enumerate(kharaz.EXPERIMENT) if a > critical + 1]
        cls.sticking = [k for k, (a, _) in enumerate(kharaz.EXPERIMENT) if a < critical - 1]
        print("RESULT kharaz beta0=%g rms_seed=%.2f rms_beta0=%.2f" % (
            cls.beta0, rms(cls.seed), rms(cls.walton)))

    def test_slidingWithinTheMeasurement(self):
        self.assertGreaterEqual(len(self.sliding), 5)
        for k in self.sliding:
            measured = kharaz.EXPERIMENT[k][1]
            for name, model in (("seed", self.seed), ("beta0", self.walton)):
                self.assertLess(abs(model[k] - measured), 3.0,
                                "%s at %g deg" % (name, kharaz.EXPERIMENT[k][0]))

    def test_seedClosureEndsRolling(self):
        for k in self.sticking:
            self.assertAlmostEqual(self.seed[k], 0.0, delta=1e-6)

    def test_beta0ReversesTheContactPoint(self):
        for k, (angle, measured) in enumerate(kharaz.EXPERIMENT):
            if 9 < angle < 31:
                self.assertLess(measured, 0)
                self.assertLess(self.walton[k], 0, "at %g deg" % angle)
        self.assertLess(rms(self.walton), 2.0)
        self.assertGreater(rms(self.seed), 2.5)


if __name__ == "__main__":
    unittest.main()
