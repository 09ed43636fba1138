"""Discharge curves of the hopper variants: parcels escaped through the
outlet against the discharge time, from the discharge logs.

    python3 plotDischarge.py OUT.png LABEL=LOG[,LOG...] [LABEL=LOG...]

Each LABEL=LOG,... is one curve; a run continued from its written times
(startFrom latestTime) has several logs, given in order (later ones
override the earlier where they overlap). Escaped = parcels at the first
step - parcels in the cloud (the hopper loses parcels only through its
outlet: the long test checks that none leaves through a wall). Prints the
counts at every 0.1 s; needs matplotlib (python3-matplotlib).

    ./Allrun calls it as
    python3 plotDischarge.py discharge.png \
        pairCollision=pairCollision/hopperEmptying/log.icoUncoupledKinematicParcelFoam \
        trajectory=trajectory/hopperEmptying/log.icoUncoupledKinematicParcelFoam
"""

import re
import sys

STEP = re.compile(r"^Time = (\S+)")
NPARC = re.compile(r"Current number of parcels\s*=\s*(\d+)")


def escaped(logs):
    """{time: parcels escaped} at every step of the logs."""
    counts, first = {}, None
    for path in logs:
        t = None
        with open(path, errors="replace") as f:
            for line in f:
                m = STEP.match(line)
                if m:
                    t = float(m.group(1))
                    continue
                m = NPARC.search(line)
                if m and t is not None:
                    n = int(m.group(1))
                    if first is None:
                        first = n
                    counts[t] = first - n
    return counts


def main(out, curves):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for spec in curves:
        label, logs = spec.split("=", 1)
        c = escaped(logs.split(","))
        if not c:
            print("%s: no parcel counts in %s" % (label, logs))
            continue
        ts = sorted(c)
        ax.plot(ts, [c[t] for t in ts], label=label)
        marks = [t for t in ts if abs(t*10 - round(t*10)) < 1e-6 and t > 0]
        print("%s: %s" % (label, " ".join("%.1f:%d" % (t, c[t]) for t in marks)))
    ax.set_xlabel("discharge time [s]")
    ax.set_ylabel("parcels escaped through the outlet")
    ax.set_title("Stock hopper, 3300 spheres of 6 mm, orifice 5 d")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print("wrote %s" % out)


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2:])
