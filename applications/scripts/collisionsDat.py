"""The trajectory model's collisions.dat, read by its column names.

The model writes, per cloud and start time of a run,
postProcessing/<cloud>/trajectoryCollision/<startTime>/collisions.dat: '#'
comment lines, the last of which names the columns ("# time pair wall
maxEvents ..."), then one row of numbers per step. read_collisions gives
the rows as dicts keyed by those names, so that no reader depends on the
column numbers (doc/reference.md, "collisions.dat").

Only the Python standard library is used.
"""

import glob
import os


class CollisionsDatError(RuntimeError):
    pass


def collisions_path(case, cloud="kinematicCloud", startTime="0"):
    """The collisions.dat of case (a folder or an object with .path) for
    the run started at startTime ("0", 0.5, ...; "latest": the run with
    the latest start time)."""
    root = os.path.join(getattr(case, "path", case), "postProcessing", cloud,
                        "trajectoryCollision")
    if startTime == "latest":
        files = glob.glob(os.path.join(root, "*", "collisions.dat"))
        if not files:
            raise CollisionsDatError("no collisions.dat under %s" % root)
        return max(files, key=lambda f: float(os.path.basename(os.path.dirname(f))))
    return os.path.join(root, str(startTime), "collisions.dat")


def read_collisions_file(path):
    """[{column name: value}] for every row of the collisions.dat at path."""
    names, rows = None, []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            if line.startswith("#"):
                words = line[1:].split()
                if words[:1] == ["time"]:
                    names = words
                continue
            if not line.strip():
                continue
            if names is None:
                raise CollisionsDatError("%s: a row before the '# time ...' line"
                                         " naming the columns" % path)
            values = line.split()
            if len(values) != len(names):
                raise CollisionsDatError("%s:%d: %d values for the %d columns %s" % (
                    path, number, len(values), len(names), " ".join(names)))
            rows.append(dict(zip(names, map(float, values))))
    if names is None:
        raise CollisionsDatError("%s: no '# time ...' line naming the columns" % path)
    return rows


def read_collisions(case, cloud="kinematicCloud", startTime="0"):
    """[{column name: value}] for every step of the run of case started at
    startTime (see collisions_path)."""
    return read_collisions_file(collisions_path(case, cloud, startTime))
