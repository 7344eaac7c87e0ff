#!/usr/bin/env python3
"""bench/python_bench.py — what the Python package costs on top of the library (not a test):

1. the per-call overhead (CPU time) of impcontact.solve() over the same solve through the C API
   (bench/solve_loop: a fresh scene, keys set, ic_solve, one value read), for the cheapest
   scene (the nondimensional Hertz problem, closed form: the overhead dominates) and an
   enriched nondimensional cell;
2. impcontact.batch() on 10,000 nondimensional cells (alpha0 in [0.05, 2], beta0 in [0.5, 5],
   solver.tol = 1e-8: the study of bench/batch.c) against impcontact --batch at the same
   --jobs, and jobs=1 against jobs=2.

    make bench-python          # or, with the build's python/ on PYTHONPATH:
    python3 bench/python_bench.py IMPCONTACT SOLVE_LOOP STUDY_GENERATOR [LINES] [REPEATS]

Medians of REPEATS runs (default 3).  Targets (issue #29): <= 20 us overhead per call; batch
>= 0.9x the program's throughput at the same --jobs; >= 1.8x from jobs=1 to 2 (on two idle
cores: on a shared machine the CPU-time figures show what idle cores give).
"""
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

import impcontact


def median_of(f, repeats):
    xs = [f() for _ in range(repeats)]
    return statistics.median(xs), min(xs), max(xs)


def per_call_overhead(solve_loop, keys, n, repeats):
    args = ["%s=%s" % (k, v) for k, v in keys.items()]
    c = subprocess.run([solve_loop, str(n), str(repeats), *args], capture_output=True, text=True, check=True)
    c_med = float(c.stdout.split()[0])
    py = {k: float(v) for k, v in keys.items()}
    for _ in range(n // 10):
        impcontact.solve(**py).lam

    def run():  # process CPU time, as bench/solve_loop: on shared cores wall time is noise
        t0 = time.process_time()
        for _ in range(n):
            impcontact.solve(**py).lam
        return (time.process_time() - t0) / n * 1e6
    p_med = median_of(run, repeats)[0]
    return c_med, p_med


def children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def self_cpu():
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


def cli_batch(prog, study, jobs):
    c0, t0 = children_cpu(), time.perf_counter()
    with open(study) as f:
        subprocess.run([prog, "-q", "-s", "solver.tol=1e-8", "--batch", "-", "--jobs", str(jobs)], stdin=f,
                       stdout=subprocess.DEVNULL, check=True)
    return time.perf_counter() - t0, children_cpu() - c0


def py_batch(cases, jobs):
    c0, t0 = self_cpu(), time.perf_counter()
    t = impcontact.batch(cases, jobs=jobs, solver_tol=1e-8)
    wall, cpu = time.perf_counter() - t0, self_cpu() - c0
    assert (t["status"] == 0).all()
    return wall, cpu


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    prog, solve_loop, gen = sys.argv[1:4]
    lines = int(sys.argv[4]) if len(sys.argv) > 4 else 10000
    repeats = int(sys.argv[5]) if len(sys.argv) > 5 else 3
    print("# impcontact %s, Python %s, NumPy %s, %d cores" % (
        impcontact.__version__, sys.version.split()[0], __import__("numpy").__version__, os.cpu_count()))
    for label, keys, n in [("nondimensional Hertz (closed form)", {"model.alpha0": 0.5, "model.beta0": 0}, 20000),
                           ("enriched cell alpha0 = 0.3, beta0 = 2", {"model.alpha0": 0.3, "model.beta0": 2}, 2000)]:
        c, p = per_call_overhead(solve_loop, keys, n, max(repeats, 5))
        print("solve() per call, %s: C API %.2f us, Python %.2f us: overhead %.2f us (median of %d runs of %d)"
              % (label, c, p, p - c, max(repeats, 5), n))
    with tempfile.TemporaryDirectory() as d:
        study = os.path.join(d, "study.jsonl")
        with open(study, "w") as f:
            subprocess.run(["sh", gen, str(lines), "1", "model.alpha0=0.05:2", "model.beta0=0.5:5"], stdout=f,
                           check=True)
        with open(study) as f:
            cases = [json.loads(l) for l in f]
        res = {}
        for jobs in (1, 2):
            res["cli", jobs] = [cli_batch(prog, study, jobs) for _ in range(repeats)]
            res["py", jobs] = [py_batch(cases, jobs) for _ in range(repeats)]
        for jobs in (1, 2):
            cw = statistics.median(w for w, _ in res["cli", jobs])
            pw = statistics.median(w for w, _ in res["py", jobs])
            cc = statistics.median(c for _, c in res["cli", jobs])
            pc = statistics.median(c for _, c in res["py", jobs])
            print("batch %d cells, jobs=%d: impcontact --batch %.0f lines/s (%.0f per CPU-s), impcontact.batch %.0f "
                  "cells/s (%.0f per CPU-s): %.3fx wall, %.3fx CPU" % (
                      lines, jobs, lines / cw, lines / cc, lines / pw, lines / pc, cw / pw, cc / pc))
        p1 = statistics.median(w for w, _ in res["py", 1])
        p2 = statistics.median(w for w, _ in res["py", 2])
        c1 = statistics.median(w for w, _ in res["cli", 1])
        c2 = statistics.median(w for w, _ in res["cli", 2])
        print("jobs=1 -> jobs=2 (wall): impcontact.batch %.3fx, impcontact --batch %.3fx (median of %d)" % (
            p1 / p2, c1 / c2, repeats))


if __name__ == "__main__":
    main()
