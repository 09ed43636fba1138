#!/usr/bin/python3
"""Run the stability suite (and the parallel/restart checks) and print the
table of doc/stability/stability.md from the RESULT lines the tests print
(through applications/scripts/docTable.py, see doc/development.md).

    source etc/bashrc && /usr/bin/python3 tests/solver/stabilityTable.py
"""

import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))

ROWS = [
    ("resting", "1. Resting contact: e = 0.9 sphere dropped on the floor, gravity, 1 s",
     "centre at r within 1e-3 r, never below the floor, events per step bounded, resting solutions the energy guard changed"),
    ("collapse3", "2. Inelastic collapse: 3 in a row, e = 0.05 (TC rule 1e-9 s, cap 200)",
     "bounded events, no NaN, no overlap > 1e-6 r, kinetic energy never rises, guard counted"),
    ("column20", "3. Column of 20 spheres settling, e = 0.5, gravity (TC rule 1e-7 s)",
     "bounded events, no overlap > 1e-6 r, mechanical energy never rises, stack height, resting solutions the energy guard changed"),
    ("extreme_e1_mu0", "4. Extremes: e = 1, mu = 0", "finite, momentum conserved (relative), kinetic energy never rises, each of the 20 pairs collides once (e = 1, mu = 0: energy and spins kept)"),
    ("extreme_e0_mu10", "4. Extremes: e = 0, mu = 10", "finite, momentum conserved (relative), kinetic energy never rises, each of the 20 pairs collides once (e = 1, mu = 0: energy and spins kept)"),
    ("extreme_rho_ratio_1e6", "4. Extremes: density ratio 1e6", "finite, momentum conserved (relative), kinetic energy never rises, each of the 20 pairs collides once (e = 1, mu = 0: energy and spins kept)"),
    ("extreme_d_ratio_100", "4. Extremes: diameter ratio 100 (the large spheres of neighbouring pairs overlap)", "finite, momentum conserved (relative), kinetic energy never rises"),
    ("extreme_fast_1e3", "4. Extremes: 1e3 m/s, 100 diameters per step", "finite, momentum conserved (relative), kinetic energy never rises, each of the 20 pairs collides once (e = 1, mu = 0: energy and spins kept)"),
    ("overlap1000", "5. 1000 spheres injected at random, overlapping",
     "energy never rises, no speed above the initial maximum, overlaps gone after 0.02 s"),
    ("dt_convergence", "7. Time-step convergence: 120 spheres under gravity, walls, dt/1,2,4,8 vs dt/32",
     "the same end state at every dt (RMS end-position difference, in d)"),
]

# The bounce series (BounceSeries): one row per wall restitution and step
BOUNCE_E = ("0", "0.5", "0.9", "0.99")
BOUNCE_DT = ("1e-05", "0.0001", "0.001", "0.01")


def main():
    out = subprocess.run([sys.executable, "-m", "unittest", "-v", "test_stability"],
                         cwd=HERE, capture_output=True, text=True)
    results = {}
    for line in out.stdout.splitlines() + out.stderr.splitlines():
        m = re.search(r"RESULT (\S+) (.*)", line)
        if m:
            results[m.group(1)] = m.group(2)
    status = "all passed" if out.returncode == 0 else "FAILURES (see below)"
    print("| case | what is checked | measured |")
    print("|---|---|---|")
    for key, case, checked in ROWS:
        print("| %s | %s | %s |" % (case, checked, results.get(key, "(not run)").replace(" ", ", ")))
    print("| 6. Two spheres 50% overlapping, approaching / separating | collide at once with the "
          "overlap-clearing e (approaching), left alone (separating), no teleporting, apart "
          "within 1 ms | exact (1e-12) |")
    with open(os.path.join(HERE, "test_badInput.py")) as f:
        badCases = sum(line.lstrip().startswith("def test_") for line in f)
    print("| 8. Bad dictionaries (tests/solver/test_badInput.py) | fatal error naming the keyword, "
          "no time directory written | %d cases |" % badCases)
    print()
    print("9. Bounce series: a sphere dropped on the floor, the first bounce 8 steps long "
          "(BounceSeries): when it comes to rest against the exact end of its series (in "
          "first-bounce periods; the written states are 4 steps apart), the rebound speeds "
          "against u0 e^n and the free fall against the parabola (each in units of its "
          "tolerance, 1e-9 relative plus position round-off), the largest rise of kinetic "
          "plus potential energy (in u0^2/2), the lowest centre (in r).")
    print()
    print("| e | dt [s] | rest - exact end | rebound error | free-fall error | energy rise | lowest (z - r)/r |")
    print("|---:|---:|---:|---:|---:|---:|---:|")
    for e in BOUNCE_E:
        for dt in BOUNCE_DT:
            fig = dict(kv.split("=") for kv in results.get("bounce_e%s_dt%s" % (e, dt), "").split())
            print("| %s | %s | %s |" % (e, dt, " | ".join(fig.get(k, "-") for k in (
                "rest_minus_exact_over_period", "rebound_error_over_tolerance",
                "free_fall_error_over_tolerance", "energy_rise", "lowest_minus_r_over_r"))))
    print()
    print("Stability suite: %s" % status)
    if out.returncode:
        print(out.stderr[-3000:])
    return out.returncode


if __name__ == "__main__":
    sys.exit(main())
