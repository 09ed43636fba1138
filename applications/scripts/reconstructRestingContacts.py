#!/usr/bin/python3
"""Put every processor's resting contacts into a reconstructed time.

    applications/scripts/reconstructRestingContacts.py [-case DIR]
        [-time T | -latestTime] [-cloud NAME]

reconstructPar copies the uniform folder of processor0 only, so a
reconstructed time holds the resting contacts (the carried impulses of the
trajectory collision model, doc/reference.md "Restart files") of
processor0's parcels only. Run this after reconstructPar: it reads

    processor*/<T>/uniform/lagrangian/<cloud>/<cloud>RestingContacts

and writes all their contacts, each once, to

    <T>/uniform/lagrangian/<cloud>/<cloud>RestingContacts

so that a serial restart from the reconstructed time continues as the
decomposed run would have. v1912's reconstructPar also leaves out the
colliding parcels' collision records (collisionRecords*, the stock
pairCollision's contact histories), without which the cloud cannot be
read back; the trajectory model keeps none (every parcel's lists are
empty), so the script writes them empty for the reconstructed parcels where
they are missing. Default: every time the processors hold, and
the cloud kinematicCloud. A processor file that is not as the model writes
it stops the script with a message naming the file and the entry; nothing
is written then.
"""

import argparse
import os
import re
import sys

HEADER = """/*--------------------------------*- C++ -*----------------------------------*\\
  =========                 |
  \\\\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox
   \\\\    /   O peration     |
    \\\\  /    A nd           |
     \\\\/     M anipulation  |
\\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    location    "%s";
    object      %s;
}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

// Impulses of the resting contacts carried into the next step (the
// trajectory collision model's warm start), see doc/reference.md: restart
// files; gathered from the processors by reconstructRestingContacts.py
"""

ENTRIES = (("bodies", 6), ("impulses", 4), ("faceCentres", 3))


class FileError(RuntimeError):
    pass


def entry(text, key, width, path):
    """The list of tuples of `key N ( (...) ... );`"""
    m = re.search(r"\b%s\s+(\d+)\s*\(" % key, text)
    if not m:
        raise FileError("%s: no entry '%s'" % (path, key))
    depth, i = 1, m.end()
    while depth and i < len(text):
        depth += {"(": 1, ")": -1}.get(text[i], 0)
        i += 1
    if depth:
        raise FileError("%s: entry '%s' is not closed" % (path, key))
    items = re.findall(r"\(([^()]*)\)", text[m.end():i - 1])
    rows = [tuple(v.split()) for v in items]
    if len(rows) != int(m.group(1)) or any(len(r) != width for r in rows):
        raise FileError("%s: entry '%s' has not %s tuples of %d" % (path, key, m.group(1), width))
    return rows


def read(path):
    text = re.sub(r"//[^\n]*", "", open(path).read())
    m = re.search(r"\bcontacts\s+(\d+)\s*;", text)
    if not m:
        raise FileError("%s: no entry 'contacts'" % path)
    lists = [entry(text, key, width, path) for key, width in ENTRIES]
    if any(len(l) != int(m.group(1)) for l in lists):
        raise FileError("%s: contacts, bodies, impulses and faceCentres do not agree" % path)
    return list(zip(*lists))


def times(case):
    proc = os.path.join(case, "processor0")
    out = []
    for name in os.listdir(proc):
        try:
            out.append((float(name), name))
        except ValueError:
            pass
    return [n for _, n in sorted(out)]


def gather(case, time, cloud):
    """Every processor's contacts at time, each once (by its bodies)"""
    rel = os.path.join(time, "uniform", "lagrangian", cloud, cloud + "RestingContacts")
    procs = sorted((d for d in os.listdir(case) if re.match(r"processor\d+$", d)),
                   key=lambda d: int(d[9:]))
    seen, contacts, files = set(), [], 0
    for p in procs:
        path = os.path.join(case, p, rel)
        if not os.path.isfile(path):
            continue
        files += 1
        for c in read(path):
            if c[0] not in seen:
                seen.add(c[0])
                contacts.append(c)
    return rel, contacts, files


def write(case, rel, contacts, cloud):
    path = os.path.join(case, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    lines = [HEADER % (os.path.dirname(rel), cloud + "RestingContacts"),
             "contacts        %d;" % len(contacts)]
    for k, (key, _) in enumerate(ENTRIES):
        lines.append("%-15s %d" % (key, len(contacts)))
        lines.append("(")
        lines += ["    (%s)" % " ".join(c[k]) for c in contacts]
        lines.append(");")
    lines.append("\n// ************************************************************************* //")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


RECORDS = (("PairAccessed", "labelFieldField"), ("PairOrigProcOfOther", "labelFieldField"),
           ("PairOrigIdOfOther", "labelFieldField"), ("PairData", "vectorFieldField"),
           ("WallAccessed", "labelFieldField"), ("WallPRel", "vectorFieldField"),
           ("WallData", "vectorFieldField"))


def emptyRecords(case, time, cloud):
    """The collision records of the reconstructed cloud, empty, where missing;
    how many files written"""
    folder = os.path.join(case, time, "lagrangian", cloud)
    ids = os.path.join(folder, "origId")
    if not os.path.isfile(ids):
        return 0
    m = re.search(r"\n(\d+)\s*\(", re.sub(r"//[^\n]*", "", open(ids).read()))
    if not m:
        raise FileError("%s: no parcel count" % ids)
    n, written = int(m.group(1)), 0
    for name, cls in RECORDS:
        path = os.path.join(folder, "collisionRecords" + name)
        if os.path.isfile(path):
            continue
        head = HEADER.split("// Impulses")[0].replace("class       dictionary;", "class       %s;" % cls)
        with open(path, "w") as f:
            f.write(head % (os.path.join(time, "lagrangian", cloud), "collisionRecords" + name))
            f.write("\n%d\n(\n%s)\n" % (n, "0()\n" * n))
        written += 1
    return written


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("-case", default=".")
    group = ap.add_mutually_exclusive_group()
    group.add_argument("-time")
    group.add_argument("-latestTime", action="store_true")
    ap.add_argument("-cloud", default="kinematicCloud")
    args = ap.parse_args()
    case = os.path.abspath(args.case)
    if not os.path.isdir(os.path.join(case, "processor0")):
        sys.exit("reconstructRestingContacts.py: %s has no processor0 directory" % case)
    all_times = times(case)
    chosen = [args.time] if args.time else all_times[-1:] if args.latestTime else all_times
    try:
        gathered = [(t,) + gather(case, t, args.cloud) for t in chosen]
    except FileError as err:
        sys.exit("reconstructRestingContacts.py: %s; nothing written" % err)
    for t, rel, contacts, files in gathered:
        if files:
            write(case, rel, contacts, args.cloud)
            print("time %s: %d resting contacts from %d processor(s)" % (t, len(contacts), files))
        try:
            records = emptyRecords(case, t, args.cloud)
        except FileError as err:
            sys.exit("reconstructRestingContacts.py: %s" % err)
        if records:
            print("time %s: %d empty collision-record fields written" % (t, records))


if __name__ == "__main__":
    main()
