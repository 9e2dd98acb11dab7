#!/usr/bin/python3
"""Error against run time: a validation case run over resolutions (and solver settings).

    mpsErrorVsTime [-case damBreak|hydrostatic|laplace|dropPeriod] [-resolutions N,N,...]
                   [-solutions FILE,FILE,...] [-tolerances T,T,...] [-work DIR] [-output DIR]
                   [-threads N] [-set KEY VALUE]...

Each run copies the case's tutorial into WORK, sets the particle spacing from the resolution N
(particles across the case's length scale), optionally a system/mpsSolution file and a PPE
tolerance, runs mpsParticleGen and mpsOvertoppingFoam, takes the wall time from the solver's run
summary and measures the error against the case's reference with the checker the regression tests
use (build/test/). It writes OUTPUT/errorVsTime_<case>.dat (one row per run, `#` header) and
OUTPUT/errorVsTime_<case>.png (log-log error against wall time, one line per solver setting), and
prints the observed order of convergence (least-squares slope of log error against log l0).

Cases, their resolution and their reference:
    damBreak     N = L / l0 (column width L = 0.146 m); RMS deviation of the surge front from
                 Koshizuka & Oka (1996), 0.5 <= T <= 3 (test/data/koshizuka_oka_1996_front.csv)
    hydrostatic  N = H / l0 (depth H = 0.25 m); bottom pressure against rho g h after 2 s (exact)
    laplace      N = R / l0 (drop radius R = 1 mm); mean inner pressure against sigma / R (exact)
    dropPeriod   N = a / l0 (square side a = 1.75 mm); first mode-4 period of the square drop
                 against Rayleigh/Lamb, omega^2 = n (n^2 - 1) sigma / (rho R^3) (exact)
"""
import argparse
import math
import os
import re
import shutil
import subprocess
import sys
import time

PROJECT = os.environ.get("MPS_PROJECT_DIR") or os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
TUTORIALS = os.path.join(PROJECT, "tutorials")
CHECKERS = os.path.join(PROJECT, "build", "test")
DATA = os.path.join(PROJECT, "test", "data")

# A checker is run with limits it cannot reach, so that it reports its figure and does not judge.
CASES = {
    "damBreak": {
        "tutorial": "damBreak",
        "length": 0.146,
        "resolutions": [10, 14, 20, 28],
        "checker": ["damBreakFront", "{case}", os.path.join(DATA, "koshizuka_oka_1996_front.csv"), "0.175", "1e9"],
        "figure": r"RMS relative deviation over .*: ([0-9.eE+-]+) %",
        "error": "RMS deviation of the surge front from experiment",
    },
    "hydrostatic": {
        "tutorial": "hydrostatic",
        "length": 0.25,
        "resolutions": [10, 15, 25],
        "checker": ["hydrostaticPressure", "{case}", "1.0", "1e9"],
        "figure": r"Bottom pressure deviation: ([0-9.eE+-]+) %",
        "error": "bottom pressure against rho g h",
    },
    "laplace": {
        "tutorial": "staticDroplet",
        "length": 1e-3,
        "resolutions": [10, 14, 20],
        "checker": ["droplet", "laplace", "{case}", "2e-3", "1e9"],
        "figure": r"deviation ([0-9.eE+-]+) %",
        "error": "drop pressure against sigma / R",
    },
    "dropPeriod": {
        "tutorial": "squareDroplet",
        "length": 1.75e-3,
        "resolutions": [21, 27, 35],
        "checker": ["droplet", "oscillation", "{case}", "1.75e-3", "1e9"],
        "figure": r"first period .*, ([0-9.eE+-]+) % \(limit",
        "error": "first mode-4 period against theory",
    },
}


def fail(message):
    sys.exit("mpsErrorVsTime: " + message)


def set_entries(case_dir, entries):
    """Override dictionary entries as the tests do (etc/setEntries)."""
    if not entries:
        return
    args = " ".join("'%s' '%s'" % (k, v) for k, v in entries)
    script = '. "%s/etc/setEntries" && setEntries "%s" %s' % (PROJECT, case_dir, args)
    if subprocess.run(["bash", "-c", script]).returncode != 0:
        fail("-set: %s (the message above names the entry)" % " ".join("%s %s" % tuple(kv) for kv in entries))


def run_case(spec, n, solution, tolerance, work, threads, extra):
    tag = "N%d" % n
    if solution:
        tag += "_" + os.path.splitext(os.path.basename(solution))[0]
    if tolerance:
        tag += "_tol" + tolerance
    case_dir = os.path.join(work, tag)
    shutil.rmtree(case_dir, ignore_errors=True)
    shutil.copytree(os.path.join(TUTORIALS, spec["tutorial"]), case_dir,
                    ignore=shutil.ignore_patterns("[0-9]*", "log.*", "postProcessing", "particles.pvd",
                                                  "cases", "figures"))
    l0 = spec["length"] / n
    entries = [("particleDict.particleSpacing", "%.10g" % l0)]
    if spec["tutorial"] == "squareDroplet":
        # Lattice points on whole multiples of l0 for an odd count, halfway for an even one.
        half = 0.5 * l0 if n % 2 else 0.0
        entries.append(("particleDict.origin", "[%.10g, %.10g]" % (half, half)))
    if solution:
        shutil.copy(solution, os.path.join(case_dir, "system", "mpsSolution"))
    if tolerance:
        entries.append(("mpsSolution.tolerance", tolerance))
    entries += extra
    set_entries(case_dir, entries)
    env = dict(os.environ, MPS_PROJECT_DIR=PROJECT)
    if threads:
        env["OMP_NUM_THREADS"] = str(threads)
    start = time.time()
    result = subprocess.run(["./Allrun"], cwd=case_dir, env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.STDOUT)
    elapsed = time.time() - start
    log = os.path.join(case_dir, "log.mpsOvertoppingFoam")
    text = open(log).read() if os.path.exists(log) else ""
    summary = re.search(r"Run summary: (\d+) steps, (\d+) particles, wall time ([0-9.eE+-]+) s", text)
    if result.returncode != 0 or not summary:
        fail("%s: the run failed (exit %d); see %s" % (tag, result.returncode, log))
    checker = [os.path.join(CHECKERS, spec["checker"][0])] + [a.format(case=case_dir) for a in spec["checker"][1:]]
    if not os.access(checker[0], os.X_OK):
        fail("no checker %s: build the project first (./Allwmake)" % checker[0])
    out = subprocess.run(checker, capture_output=True, text=True).stdout
    figure = re.search(spec["figure"], out)
    if not figure:
        fail("%s: no figure in the output of %s:\n%s" % (tag, os.path.basename(checker[0]), out))
    return {
        "N": n, "l0": l0, "solution": os.path.basename(solution) if solution else "tutorial",
        "tolerance": tolerance or "tutorial", "steps": int(summary.group(1)),
        "particles": int(summary.group(2)), "wall": float(summary.group(3)), "total": elapsed,
        "error": abs(float(figure.group(1))) / 100.0,
    }


def order(rows):
    """Least-squares slope of log error against log l0 (needs two resolutions and nonzero errors)."""
    pts = [(math.log(r["l0"]), math.log(r["error"])) for r in rows if r["error"] > 0]
    if len(pts) < 2:
        return float("nan")
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx if sxx > 0 else float("nan")


def plot(rows, spec, case, output):
    """errorVsTime_<case>.png: log-log error against wall time, one line per solver setting."""
    settings = sorted({(r["solution"], r["tolerance"]) for r in rows})
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker

    fig, ax = plt.subplots(figsize=(6, 4.5))
    for s in settings:
        rs = sorted((r for r in rows if (r["solution"], r["tolerance"]) == s), key=lambda r: r["N"])
        label = s[0] if len(settings) == 1 or s[1] == "tutorial" else "%s, tol %s" % s
        ax.plot([r["wall"] for r in rs], [max(r["error"], 1e-12) for r in rs], "o-", label=label)
        for r in rs if s == settings[0] else []:
            ax.annotate("N=%d" % r["N"], (r["wall"], max(r["error"], 1e-12)), textcoords="offset points",
                        xytext=(4, 4), fontsize=8)
    ax.set_xscale("log")
    ax.set_yscale("log")
    # Ticks at 1, 2 and 5 times the decades, plainly labelled, and limits on such ticks, so that
    # a range narrower than a decade still has labels.
    def bracket(values):
        lo, hi = min(values), max(values)
        steps = [m * 10.0 ** e for e in range(-13, 7) for m in (1.0, 2.0, 5.0)]
        return max([v for v in steps if v <= lo] or [lo]), min([v for v in steps if v >= hi] or [hi])

    ax.set_xlim(*bracket([r["wall"] for r in rows]))
    ax.set_ylim(*bracket([max(r["error"], 1e-12) for r in rows]))
    for axis in (ax.xaxis, ax.yaxis):
        axis.set_major_locator(matplotlib.ticker.LogLocator(subs=(1.0, 2.0, 5.0)))
        axis.set_major_formatter(matplotlib.ticker.FuncFormatter(lambda v, _: "%g" % v))
        axis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_xlabel("wall time of the run [s]")
    ax.set_ylabel("|%s| [-]" % spec["error"])
    ax.set_title("%s: error against run time" % case)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    png = os.path.join(output, "errorVsTime_%s.png" % case)
    fig.savefig(png, dpi=120)
    return png


def read_table(dat):
    """The rows of a table this utility wrote."""
    rows = []
    for line in open(dat):
        if line.startswith("#") or not line.strip():
            continue
        f = line.rstrip("\n").split("\t")
        rows.append({"N": int(f[0]), "l0": float(f[1]), "solution": f[2], "tolerance": f[3],
                     "particles": int(f[4]), "steps": int(f[5]), "wall": float(f[6]), "total": float(f[7]),
                     "error": float(f[8])})
    return rows


def main():
    parser = argparse.ArgumentParser(prog="mpsErrorVsTime", description=__doc__.split("\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter,
                                     epilog="\n".join(__doc__.split("\n")[2:]), add_help=False)
    parser.add_argument("-help", "-h", "--help", action="help", help="print this help and exit")
    parser.add_argument("-case", default="damBreak", choices=sorted(CASES))
    parser.add_argument("-resolutions", help="comma-separated N (default: the case's)")
    parser.add_argument("-solutions", help="comma-separated system/mpsSolution files (default: the tutorial's)")
    parser.add_argument("-tolerances", help="comma-separated PPE tolerances (default: the solution's)")
    parser.add_argument("-work", default=None, help="where the runs go (default: ./errorVsTime/<case>)")
    parser.add_argument("-output", default=".", help="where the .dat and .png go (default: .)")
    parser.add_argument("-threads", type=int, default=0, help="OMP_NUM_THREADS of the runs (default: as set)")
    parser.add_argument("-set", nargs=2, action="append", default=[], metavar=("KEY", "VALUE"),
                        help="override a dictionary entry in every run (as etc/setEntries)")
    parser.add_argument("-replot", action="store_true",
                        help="only redraw OUTPUT/errorVsTime_<case>.png from its .dat")
    args = parser.parse_args()

    spec = CASES[args.case]
    if args.replot:
        dat = os.path.join(args.output, "errorVsTime_%s.dat" % args.case)
        if not os.path.isfile(dat):
            fail("-replot: no table %s" % dat)
        print("Wrote %s" % plot(read_table(dat), spec, args.case, args.output))
        return
    try:
        resolutions = [int(n) for n in args.resolutions.split(",")] if args.resolutions else spec["resolutions"]
    except ValueError:
        fail("-resolutions: expected comma-separated whole numbers, got '%s'" % args.resolutions)
    if any(n < 1 for n in resolutions):
        fail("-resolutions: expected whole numbers >= 1 (particles across the length scale), got '%s'"
             % args.resolutions)
    if args.threads < 0:
        fail("-threads: expected a number of threads >= 1 (0: as set), got %d" % args.threads)
    solutions = [os.path.abspath(s) for s in args.solutions.split(",")] if args.solutions else [None]
    for s in solutions:
        if s and not os.path.isfile(s):
            fail("-solutions: no file '%s'" % s)
    tolerances = args.tolerances.split(",") if args.tolerances else [None]
    work = os.path.abspath(args.work or os.path.join("errorVsTime", args.case))
    for directory in (work, args.output):
        try:
            os.makedirs(directory, exist_ok=True)
        except OSError as error:
            fail("cannot write the directory %s: %s" % (directory, error.strerror or error))

    rows = []
    for solution in solutions:
        for tolerance in tolerances:
            for n in resolutions:
                row = run_case(spec, n, solution, tolerance, work, args.threads, args.set)
                rows.append(row)
                print("%-10s N = %3d  %-20s tol %-8s %6d particles %6d steps  wall %8.2f s  error %.4g"
                      % (args.case, n, row["solution"], row["tolerance"], row["particles"], row["steps"],
                         row["wall"], row["error"]), flush=True)

    settings = sorted({(r["solution"], r["tolerance"]) for r in rows})
    dat = os.path.join(args.output, "errorVsTime_%s.dat" % args.case)
    with open(dat, "w") as f:
        f.write("# mpsErrorVsTime -case %s: error = |%s| [-]\n" % (args.case, spec["error"]))
        for s in settings:
            f.write("# observed order (slope of log error against log l0), %s tol %s: %.3f\n"
                    % (s[0], s[1], order([r for r in rows if (r["solution"], r["tolerance"]) == s])))
        f.write("# N [-]\tl0 [m]\tsolution\ttolerance\tparticles [-]\tsteps [-]\twall time [s]\t"
                "run incl. set-up [s]\terror [-]\n")
        for r in rows:
            f.write("%d\t%.6g\t%s\t%s\t%d\t%d\t%.4f\t%.4f\t%.6g\n" % (r["N"], r["l0"], r["solution"], r["tolerance"],
                                                                  r["particles"], r["steps"], r["wall"], r["total"],
                                                                  r["error"]))
    for s in settings:
        print("observed order, %s tol %s: %.3f" % (s[0], s[1],
                                                   order([r for r in rows if (r["solution"], r["tolerance"]) == s])))

    png = plot(rows, spec, args.case, args.output)
    print("Wrote %s and %s" % (dat, png))


if __name__ == "__main__":
    main()
