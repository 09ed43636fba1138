"""Bad dictionaries and parcels: the solver stops with a fatal error that
names the keyword or value and what is allowed, and writes no time
directory (nothing already written is lost: 0/ stays as it was)."""

import os
import re
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "applications", "scripts"))

from trajectoryCase import BoxCase, Parcel, foam_file  # noqa: E402

WORK = os.environ.get("TC_TEST_WORK", os.path.join(tempfile.gettempdir(), "trajectoryCollisionTests"))


class BadInput(unittest.TestCase):
    def expectFatal(self, name, coeffs, fragments, edit=None, solver=None, command=None,
                    **caseKw):
        """The case of name stops with a fatal error whose message holds
        every fragment; solver: the solver of the case (default
        icoUncoupledKinematicParcelFoam); command: run this instead of the
        solver; caseKw: more of BoxCase's settings."""
        kw = dict(caseKw)
        if solver:
            kw["solver"] = solver
        case = BoxCase(os.path.join(WORK, "BadInput_" + name), deltaT=1e-4, endTime=3e-4,
                       coeffs=coeffs, **kw)
        case.write([Parcel((0.05, 0.05, 0.05), (1, 0, 0)), Parcel((0.06, 0.05, 0.05), (-1, 0, 0))])
        case.prepare()
        if edit:
            edit(case)
        zeroBefore = sorted(os.listdir(os.path.join(case.path, "0")))
        if command:
            rc, case.log = case._run(command, command[0], check=False)
        else:
            rc = case.solve(check=False)
        self.assertNotEqual(rc, 0, "solver accepted %s" % name)
        self.assertIn("FOAM FATAL", case.log)
        for fragment in fragments:
            self.assertIn(fragment, case.log, "message lacks %r:\n%s" % (fragment, case.log[-1500:]))
        times = [d for d in os.listdir(case.path) if re.fullmatch(r"[0-9.e+-]+", d) and d != "0"]
        self.assertEqual(times, [], "time directories written")
        self.assertEqual(sorted(os.listdir(os.path.join(case.path, "0"))), zeroBefore)
        self.assertNotIn("nan", case.log.lower().replace("nano", ""))

    def test_unknownKeyword(self):
        self.expectFatal("unknownKeyword", {"e": 0.9, "mu": 0.3, "restitution": 0.9},
                         ["Unknown keyword 'restitution'", "Allowed keywords"])

    def test_restitutionAboveOne(self):
        self.expectFatal("eAboveOne", {"e": 1.2, "mu": 0.3},
                         ["e = 1.2", "[0, 1]"])

    def test_restitutionNegative(self):
        self.expectFatal("eNegative", {"e": -0.1, "mu": 0.3}, ["e = -0.1", "restitution coefficient must lie in [0, 1]"])

    def test_negativeFriction(self):
        self.expectFatal("muNegative", {"e": 0.9, "mu": -0.3}, ["mu = -0.", "Coulomb friction coefficient must be finite and >= 0"])

    def test_missingRestitution(self):
        self.expectFatal("eMissing", {"mu": 0.3}, ["'e'"])

    def test_wallRestitution(self):
        self.expectFatal("wallE", {"e": 0.9, "mu": 0.3, "walls": {"walls": {"e": 2, "mu": 0.1}}},
                         ["e = 2", "walls.walls", "[0, 1]"])

    def test_wallsEntryMatchesNoPatch(self):
        self.expectFatal("wallsNoMatch", {"e": 0.9, "mu": 0.3,
                                          "walls": {"floor": {"e": 0.8, "mu": 0.1}}},
                         ["walls entry 'floor' matches no patch", "walls"])

    def test_wallsRegexMatchesNoHandledPatch(self):
        self.expectFatal("wallsRegexNoMatch", {"e": 0.9, "mu": 0.3,
                                               "walls": {'"floor.*"': {"e": 0.8, "mu": 0.1}}},
                         ["floor.*", "matches no wall, symmetry or symmetryPlane patch"])

    def test_lubricationNegative(self):
        self.expectFatal("lubricationNegative", {"e": 0.9, "mu": 0.3, "lubrication": -35},
                         ["lubrication = -35", "lubrication coefficient beta", ">= 0"])

    def test_lubricationNotANumber(self):
        self.expectFatal("lubricationWord", {"e": 0.9, "mu": 0.3, "lubrication": "wet"},
                         ["trajectoryCoeffs.lubrication", "expected scalar"])

    def test_wallLubricationNegative(self):
        self.expectFatal("wallLubrication", {"e": 0.9, "mu": 0.3,
                                             "walls": {"walls": {"e": 0.8, "mu": 0.1,
                                                                 "lubrication": -1}}},
                         ["lubrication = -1", "walls.walls"])

    def test_zeroAreaWallFace(self):
        """A wall face collapsed to a line (two of its points moved onto the
        other two): the model names the face and its patch, the run stops
        before the first step. (The fluid's own set-up divides by the
        face's zero distance first: run with FOAM_SIGFPE off, as a user
        whose fluid accepts such a face would be.)"""
        def collapse(case):
            mesh = os.path.join(case.path, "constant", "polyMesh")
            with open(os.path.join(mesh, "boundary")) as f:
                boundary = f.read()
            start = int(re.search(r"walls\s*\{[^}]*startFace\s+(\d+);", boundary).group(1))
            with open(os.path.join(mesh, "faces")) as f:
                faces = re.findall(r"^4\((\d+) (\d+) (\d+) (\d+)\)$", f.read(), re.M)
            p0, p1, p2, p3 = map(int, faces[start])
            path = os.path.join(mesh, "points")
            with open(path) as f:
                text = f.read()
            head, body = text.split("(\n", 1)
            points = re.findall(r"^\(([^)]*)\)$", body, re.M)
            points[p2], points[p3] = points[p1], points[p0]
            with open(path, "w") as f:
                f.write(head + "(\n" + "\n".join("(%s)" % q for q in points) + "\n)\n")
        before = os.environ.get("FOAM_SIGFPE")
        os.environ["FOAM_SIGFPE"] = "false"
        try:
            self.expectFatal("zeroAreaFace", {"e": 0.9, "mu": 0.3,
                                              "walls": {"walls": {"e": 0.8, "mu": 0.1}}},
                             ["Wall face 0 of patch walls", "has zero area",
                              "trajectoryCoeffs.walls"], edit=collapse)
        finally:
            if before is None:
                del os.environ["FOAM_SIGFPE"]
            else:
                os.environ["FOAM_SIGFPE"] = before

    def test_parallelUnknown(self):
        self.expectFatal("parallelUnknown", {"e": 0.9, "mu": 0.3, "parallel": "both"},
                         ["Unknown parallel 'both'", "halo", "replicated"])

    def test_wallsNotADictionary(self):
        self.expectFatal("wallsWord", {"e": 0.9, "mu": 0.3, "walls": "walls"},
                         ["walls"])

    def test_wallsEntryNotADictionary(self):
        self.expectFatal("wallsEntryWord", {"e": 0.9, "mu": 0.3, "walls": {"walls": 0.9}},
                         ["walls entry 'walls' must be a dictionary", "e <0..1>"])

    def test_wallsLiteralNonWallPatch(self):
        self.expectFatal("wallsCyclic", {"e": 0.9, "mu": 0.3,
                                         "walls": {"xPeriodic0": {"e": 0.8, "mu": 0.1}}},
                         ["walls entry 'xPeriodic0'", "type cyclic",
                          "only wall, symmetry and symmetryPlane patches"], periodic="x")

    def test_rotationNotASwitch(self):
        self.expectFatal("rotationWord", {"e": 0.9, "mu": 0.3, "rotation": "maybe"},
                         ["rotation", "maybe"])

    def test_orderedNotASwitch(self):
        self.expectFatal("orderedWord", {"e": 0.9, "mu": 0.3, "ordered": "sometimes"},
                         ["ordered", "sometimes"])

    def test_missingFriction(self):
        self.expectFatal("muMissing", {"e": 0.9}, ["'mu'"])

    def test_negativeContactDuration(self):
        self.expectFatal("contactDurationNegative", {"e": 0.9, "mu": 0.3, "contactDuration": -1e-7},
                         ["contactDuration = -9.99999", "must be finite and >= 0"])

    def erosionCase(self, erosion, walls=True):
        coeffs = {"e": 0.9, "mu": 0.3, "erosion": erosion}
        if walls:
            coeffs["walls"] = {"walls": {"e": 0.8, "mu": 0.2}}
        return coeffs

    def test_erosionPatchMatchesNothing(self):
        self.expectFatal("erosionNoPatch", self.erosionCase({"patches": ["floor"], "models": ["finnie"]}),
                         ["floor", "erosion"])

    def test_erosionPatchNotInWalls(self):
        self.expectFatal("erosionNotInWalls", self.erosionCase({"patches": ["walls"], "models": ["finnie"]},
                                                               walls=False),
                         ["walls", "erosion"])

    def test_erosionUnknownModel(self):
        self.expectFatal("erosionModel", self.erosionCase({"patches": ["walls"], "models": ["grant"]}),
                         ["grant", "finnie", "oka", "ecrc"])

    def test_erosionUnknownKeyword(self):
        self.expectFatal("erosionKeyword", self.erosionCase({"patches": ["walls"], "models": ["finnie"],
                                                             "depth": 1}),
                         ["Unknown keyword 'depth'"])

    def test_erosionNegativeCoefficient(self):
        self.expectFatal("erosionNegative", self.erosionCase({"patches": ["walls"], "models": ["oka"],
                                                              "okaCoeffs": {"E90": -1}}),
                         ["E90 = -1", "erosion.okaCoeffs", "must be finite and > 0"])

    def test_nParticleInfinite(self):
        """OpenFOAM's own reader refuses inf (and nan) in a field file,
        naming the file: nothing the model sees."""
        self.expectFatal("nParticleInf", {"e": 0.9, "mu": 0.3},
                         ["kinematicCloud/nParticle", "expected scalar"],
                         self.nParticleEdit("inf"))

    def parcelFieldEdit(self, field, values):
        def edit(case):
            path = os.path.join(case.path, "0", "lagrangian", "kinematicCloud", field)
            with open(path) as f:
                text = f.read()
            head = text[:text.index("}", text.index("FoamFile")) + 1]
            with open(path, "w") as f:
                f.write(head + "\n\n2(%s)\n" % " ".join(values))
        return edit

    def test_parcelDiameterZero(self):
        self.expectFatal("parcelD", {"e": 0.9, "mu": 0.3},
                         ["origProc 0, origId 1", "d = 0", "finite and > 0"],
                         self.parcelFieldEdit("d", ["0.002", "0"]))

    def test_parcelDensityNegative(self):
        self.expectFatal("parcelRho", {"e": 0.9, "mu": 0.3},
                         ["origProc 0, origId 1", "rho = -2500", "finite and > 0"],
                         self.parcelFieldEdit("rho", ["2500", "-2500"]))

    def test_parcelVelocityInfinite(self):
        """OpenFOAM's reader refuses inf in U, naming the file (the model's
        own check, for velocities that become infinite in a run, names the
        parcel)."""
        self.expectFatal("parcelUWord", {"e": 0.9, "mu": 0.3},
                         ["kinematicCloud/U", "expected scalar"],
                         self.parcelFieldEdit("U", ["(1 0 0)", "(inf 0 0)"]))

    def corruptRestart(self, name, corrupt, fragments):
        """A sphere resting on the floor under gravity, written after 3 steps
        with its carried resting contact; the file corrupted, the restart
        stops with a fatal error naming the file (and what is wrong), and
        the written times stay as they were."""
        case = BoxCase(os.path.join(WORK, "BadInput_restart_" + name), deltaT=1e-4, endTime=3e-4,
                       writeInterval=3, g=(0, 0, -9.81), forces=["gravity"],
                       coeffs={"e": 0.9, "mu": 0.3, "walls": {"walls": {"e": 0.9, "mu": 0.3}}})
        case.run([Parcel((0.05, 0.05, 0.001), (0, 0, 0), d=0.002)])
        path = os.path.join(case.path, "0.0003", "uniform", "lagrangian", "kinematicCloud",
                            "kinematicCloudRestingContacts")
        with open(path) as f:
            text = f.read()
        self.assertRegex(text, r"contacts\s+[1-9]\d*;")
        with open(path, "w") as f:
            f.write(corrupt(text))
        def times():
            return sorted(d for d in os.listdir(case.path) if re.fullmatch(r"[0-9.e+-]+", d))
        before = times()
        case.endTime = 6e-4
        case.startFrom = "latestTime"
        case._writeControl()
        rc, log = case._run([case.solver], case.solver + ".restart", check=False)
        self.assertNotEqual(rc, 0)
        self.assertIn("FOAM FATAL", log)
        self.assertIn("kinematicCloudRestingContacts", log)
        for fragment in fragments:
            self.assertIn(fragment, log, log[-1500:])
        self.assertEqual(times(), before)

    def test_restartCountMismatch(self):
        self.corruptRestart("count", lambda t: re.sub(r"contacts\s+(\d+);",
                                                      lambda m: "contacts %d;" % (int(m.group(1)) + 1), t),
                            ["do not agree", "remove it to restart without"])

    def test_restartNegativeImpulse(self):
        self.corruptRestart("negative", lambda t: re.sub(r"impulses\s+(\d+)\(\(([^ ]+)",
                                                         r"impulses \1((-1", t),
                            ["contact 0", "the normal one >= 0"])

    def test_restartGarbage(self):
        self.corruptRestart("garbage", lambda t: re.sub(r"impulses[^;]*;", "impulses oops;", t),
                            ["impulses"])

    def test_restartNotANumber(self):
        self.corruptRestart("nan", lambda t: re.sub(r"impulses\s+(\d+)\(\(([^ ]+)",
                                                    r"impulses \1((nan", t),
                            ["impulses"])

    def test_unknownWallKeyword(self):
        self.expectFatal("wallKeyword", {"e": 0.9, "mu": 0.3,
                                         "walls": {"walls": {"e": 0.8, "mu": 0.1, "f": 0.3}}},
                         ["Unknown keyword 'f'"])

    def test_tangentialRestitutionOutOfRange(self):
        self.expectFatal("beta0", {"e": 0.9, "mu": 0.3, "beta0": 1.5},
                         ["beta0 = 1.5", "must lie in [-1, 1]"])
        self.expectFatal("wallBeta0", {"e": 0.9, "mu": 0.3,
                                       "walls": {"walls": {"e": 0.9, "mu": 0.1, "beta0": -2}}},
                         ["beta0 = -2", "walls.walls", "must lie in [-1, 1]"])

    def test_badMaxEvents(self):
        self.expectFatal("maxEvents", {"e": 0.9, "mu": 0.3, "maxEventsPerParcel": 0},
                         ["maxEventsPerParcel = 0", "must lie in [1, 2147483647]"])

    def test_infiniteContactDuration(self):
        """Infinity, made by #eval with OpenFOAM's FPE trap off (a literal
        1e999 is refused by OpenFOAM's own reader)."""
        old = os.environ.get("FOAM_SIGFPE")
        os.environ["FOAM_SIGFPE"] = "false"
        try:
            self.expectFatal("contactDuration", {"e": 0.9, "mu": 0.3, "contactDuration": "#eval{ 1e300*1e300 }"},
                             ["contactDuration = inf", "must be finite and >= 0"])
        finally:
            if old is None:
                del os.environ["FOAM_SIGFPE"]
            else:
                os.environ["FOAM_SIGFPE"] = old

    def test_erosionCoefficients(self):
        """Erosion coefficients <= 0 would divide by zero (Finnie's p psi K)
        or give inf/NaN fields: each is checked by name."""
        for model, coeffs, key in (("finnie", "finnieCoeffs", "p"), ("finnie", "finnieCoeffs", "K"),
                                   ("oka", "okaCoeffs", "dRef"), ("ecrc", "ecrcCoeffs", "BH")):
            self.expectFatal("erosion_" + key, {
                "e": 0.9, "mu": 0.3, "walls": {"walls": {"e": 0.8, "mu": 0.2}},
                "erosion": {"patches": ["walls"], "models": [model], coeffs: {key: 0}}},
                ["%s = 0" % key, "erosion.%s" % coeffs, "must be finite and > 0"])

    def test_negativeRestingSpeed(self):
        self.expectFatal("restingSpeed", {"e": 0.9, "mu": 0.3, "restingSpeed": -1},
                         ["restingSpeed = -1", "must be finite and >= 0"])

    def test_negativeRestingOverlap(self):
        self.expectFatal("restingOverlap", {"e": 0.9, "mu": 0.3, "restingOverlap": -0.1},
                         ["restingOverlap = -0.1", "must be finite and >= 0"])

    def test_negativeSortInterval(self):
        self.expectFatal("sortInterval", {"e": 0.9, "mu": 0.3, "sortInterval": -2},
                         ["sortInterval = -2", "must be >= 0"])

    def nParticleEdit(self, value):
        def edit(case):
            path = os.path.join(case.path, "0", "lagrangian", "kinematicCloud", "nParticle")
            with open(path) as f:
                text = f.read()
            with open(path, "w") as f:
                # written as a uniform list, "2{1}"; the second parcel is bad
                f.write(text.replace("2{1}", "2(1 %s)" % value))
        return edit

    def test_nParticleZero(self):
        self.expectFatal("nParticleZero", {"e": 0.9, "mu": 0.3},
                         ["origProc 0, origId 1", "nParticle = 0", "finite number of particles > 0"],
                         self.nParticleEdit("0"))

    def test_nParticleNegative(self):
        self.expectFatal("nParticleNegative", {"e": 0.9, "mu": 0.3},
                         ["origProc 0, origId 1", "nParticle = -2.5", "> 0"],
                         self.nParticleEdit("-2.5"))

    def test_parcelsUnknown(self):
        self.expectFatal("parcelsUnknown", {"e": 0.9, "mu": 0.3, "parcels": "equivalentSize"},
                         ["parcels = equivalentSize", "Allowed", "equivalentVolume", "particle"])

    def test_parcelsNumber(self):
        self.expectFatal("parcelsNumber", {"e": 0.9, "mu": 0.3, "parcels": 8},
                         ["parcels = 8", "Allowed", "equivalentVolume"])

    def test_scaleRestitutionNotBool(self):
        self.expectFatal("scaleRestitution", {"e": 0.9, "mu": 0.3, "scaleRestitution": "maybe"},
                         ["scaleRestitution = maybe", "not a switch", "true or false"])

    def test_networkImpactsNotBool(self):
        self.expectFatal("networkImpacts", {"e": 0.9, "mu": 0.3, "networkImpacts": "sometimes"},
                         ["networkImpacts = sometimes", "not a switch", "true or false"])

    def test_scaleRestitutionWithParticle(self):
        self.expectFatal("scaleWithParticle", {"e": 0.9, "mu": 0.3, "parcels": "particle",
                                               "scaleRestitution": True},
                         ["scaleRestitution true", "needs 'parcels equivalentVolume'",
                          "scaleRestitution false"])

    def test_movingMesh(self):
        """A mesh that moves (here solid-body motion with
        icoUncoupledKinematicParcelDyMFoam) would be run against the wall
        faces gathered at start-up: refused at start-up, naming the mesh
        type."""
        def dynamicMesh(case):
            foam_file(os.path.join(case.path, "constant", "dynamicMeshDict"), "dictionary",
                      "dynamicMeshDict", DYNAMIC_MESH % "dynamicMotionSolverFvMesh")
        self.expectFatal("movingMesh", {"e": 0.9, "mu": 0.3},
                         ["Cloud kinematicCloud", "does not support a moving or topology-changing mesh",
                          "dynamicFvMesh of type 'dynamicMotionSolverFvMesh'",
                          "Supported: a static mesh"],
                         dynamicMesh, solver="icoUncoupledKinematicParcelDyMFoam")

    def test_cloneRefused(self):
        """CollidingCloud::storeState clones the collision model and
        restoreState makes the clone the live one (KinematicCloud::solve in
        steady state; no stock solver gets there, as CollidingCloud refuses
        steady state with collisions). The model refuses the copy, as stock
        pairCollision does, instead of a copy without the erosion fields
        that truncated collisions.dat."""
        self.expectFatal("clone", {"e": 0.9, "mu": 0.3},
                         ["Cloud kinematicCloud", "cannot be copied", "CollidingCloud::storeState",
                          "as with stock pairCollision"],
                         command=["Test-trajectoryClouds", "-storeState"])


# A dynamicMeshDict of the given dynamicFvMesh type, solid-body motion along x
DYNAMIC_MESH = """
dynamicFvMesh   %s;
motionSolver    solidBody;
solidBodyMotionFunction linearMotion;
linearMotionCoeffs { velocity (0.1 0 0); }
"""


if __name__ == "__main__":
    unittest.main()
