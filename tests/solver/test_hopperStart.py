"""The stock hopper's first steps (default suite; the long runs are in
test_hopper.py): the tutorial's trajectory variant, its fill to 0.01 s and
its discharge to 0.005 s, as tutorials/hopper/trajectory/Allrun -short sets
them up. 3300 spheres of 6 mm packed densely from the start, with air drag
and gravity: every parcel's path goes through the tracker's walk, and the
slowest parcels move by next to nothing in a step. Checked: both stages end
(the fill once stopped at 0.0059 s on a floating-point overflow in the
walk), no parcel is lost in the fill (3300 in the cloud at its end), the
model logs a line for every step of each stage."""

import os
import re
import shutil
import subprocess
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
WORK = os.environ.get("TC_TEST_WORK", tempfile.mkdtemp(prefix="trajectoryHopperStart"))
LOG = "log.icoUncoupledKinematicParcelFoam"


class HopperStart(unittest.TestCase):
    def test_fillAndDischargeStart(self):
        work = os.path.join(WORK, "HopperStart")
        shutil.rmtree(work, ignore_errors=True)
        for part in ("common", "trajectory"):
            shutil.copytree(os.path.join(ROOT, "tutorials", "hopper", part), os.path.join(work, part))
        env = dict(os.environ, HOPPER_SHORT_FILL="0.01", HOPPER_SHORT_EMPTY="0.005")
        run = subprocess.run(["./Allrun", "-short"], cwd=os.path.join(work, "trajectory"),
                             env=env, capture_output=True, text=True)
        for stage, end in (("hopperInitialState", 0.01), ("hopperEmptying", 0.005)):
            path = os.path.join(work, "trajectory", stage, LOG)
            self.assertTrue(os.path.isfile(path), "%s: no log (%s)" % (stage, run.stdout[-2000:]))
            log = open(path).read()
            self.assertTrue("\nEnd\n" in log, "%s did not end:\n%s" % (stage, log[-3000:]))
            steps = len(re.findall(r"^Time = ", log, re.M))
            lines = len(re.findall(r"^\s*trajectory: pair ", log, re.M))
            self.assertGreater(steps, 50)
            self.assertEqual(lines, steps, stage)
            if stage == "hopperInitialState":
                counts = re.findall(r"Current number of parcels\s*=\s*(\d+)", log)
                self.assertEqual(int(counts[-1]), 3300)
            print("RESULT hopperStart %s steps=%d" % (stage, steps))


if __name__ == "__main__":
    unittest.main()
