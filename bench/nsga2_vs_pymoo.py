#!/usr/bin/env python3
"""Peer comparison: pymoo's NSGA-II vs `shellgrid optimize --benchmark` at the same budget and seeds.

Usage (from the repository root):
    pip install pymoo            # tested with pymoo 0.6.2
    cargo build --release
    python3 bench/nsga2_vs_pymoo.py [--seeds 1 2 3 4 5] [--population 100] [--generations 100]
                                    [--shellgrid target/release/shellgrid] [--threads N] [--repeat 3]
                                    [--offspring K] [--pymoo-offspring K]

For each problem (ZDT1, ZDT2, ZDT3 with 30 variables; DTLZ2 with 12 variables and 3 objectives) and seed it
runs pymoo's NSGA2 with its defaults (SBX eta 15 prob 0.9, PM eta 20, binary tournament, duplicate
elimination) for `generations` generations of `population` (pymoo's n_gen counts the initial population,
as shellgrid's --generations does), and shellgrid with the same numbers. `--offspring K` (shellgrid) and
`--pymoo-offspring K` (pymoo's `n_offsprings`) make K children per generation instead of `population`; each
side then runs 1 + (population x generations - population) / K generations, so both spend the same
population x generations evaluations. Hypervolume of each final front
with the reference point 1.1 per objective (pymoo's HV indicator for pymoo's front; shellgrid's own
exact value for its front, cross-checked with pymoo's indicator on the pareto.csv of a second, untimed
run with -o). Times: wall clock and CPU time (the CPU time is the fairer figure on a loaded machine):
pymoo's `minimize` call (wall, and process CPU time), shellgrid's whole process (start-up, JSON output;
wall, and the child's CPU time from getrusage). Each side's time per seed is the fastest of `--repeat` runs
(both sides are deterministic, so the repeats give the same front; taking the fastest removes the noise of a
shared machine and the first run's cold caches). Prints one table with means over seeds and the ratios.
"""

import argparse
import csv
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np
from pymoo.algorithms.moo.nsga2 import NSGA2
from pymoo.indicators.hv import HV
from pymoo.optimize import minimize
from pymoo.problems import get_problem

PROBLEMS = {
    "zdt1": lambda: get_problem("zdt1", n_var=30),
    "zdt2": lambda: get_problem("zdt2", n_var=30),
    "zdt3": lambda: get_problem("zdt3", n_var=30),
    "dtlz2": lambda: get_problem("dtlz2", n_var=12, n_obj=3),
}


def fastest(repeat, label, run_once, cpu_clock, hypervolume):
    """Times `repeat` calls of `run_once()` (wall and `cpu_clock`); `hypervolume(result)`, computed outside the
    timing, must be the same for every call. Returns it with the fastest wall and CPU times."""
    walls, cpus, hvs = [], [], set()
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), cpu_clock()
        result = run_once()
        walls.append(time.perf_counter() - t0)
        cpus.append(cpu_clock() - c0)
        hvs.add(hypervolume(result))
    if len(hvs) != 1:
        sys.exit(f"{label}: repeated runs gave different hypervolumes {sorted(hvs)}")
    return hvs.pop(), min(walls), min(cpus)


def run_pymoo(name, seed, population, generations, offspring, repeat):
    problem = PROBLEMS[name]()

    def run_once():
        algorithm = NSGA2(pop_size=population, n_offsprings=offspring)
        return minimize(problem, algorithm, ("n_gen", generations), seed=seed, verbose=False)

    return fastest(repeat, f"pymoo {name} seed {seed}", run_once, time.process_time,
                   lambda res: HV(ref_point=np.full(problem.n_obj, 1.1))(res.F))


def children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run_shellgrid(exe, name, seed, population, generations, offspring, threads, repeat):
    cmd = [exe, "optimize", "--benchmark", name, "--seed", str(seed), "--population", str(population),
           "--generations", str(generations), "--offspring", str(offspring), "--json"]
    if threads:
        cmd += ["--threads", str(threads)]
    hv, wall, cpu = fastest(repeat, f"shellgrid {name} seed {seed}",
                            lambda: subprocess.run(cmd, check=True, capture_output=True, text=True), children_cpu,
                            lambda proc: json.loads(proc.stdout)["hypervolume"])
    with tempfile.TemporaryDirectory() as out:
        subprocess.run(cmd + ["-o", out], check=True, capture_output=True, text=True)
        with open(os.path.join(out, "pareto.csv")) as f:
            rows = list(csv.DictReader(f))
    n_obj = 3 if name == "dtlz2" else 2
    front = np.array([[float(r[f"f{k + 1}"]) for k in range(n_obj)] for r in rows])
    hv_check = HV(ref_point=np.full(n_obj, 1.1))(front)
    if abs(hv_check - hv) > 1e-9:
        sys.exit(f"{name} seed {seed}: shellgrid HV {hv} but pymoo's indicator gives {hv_check}")
    return hv, wall, cpu


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4, 5])
    ap.add_argument("--population", type=int, default=100)
    ap.add_argument("--generations", type=int, default=100)
    ap.add_argument("--shellgrid", default=os.path.join("target", "release", "shellgrid"))
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--problems", nargs="+", default=list(PROBLEMS))
    ap.add_argument("--repeat", type=int, default=3, help="runs per seed and side; the fastest is timed")
    ap.add_argument("--offspring", type=int, default=None, help="shellgrid's children per generation")
    ap.add_argument("--pymoo-offspring", type=int, default=None, help="pymoo's n_offsprings")
    args = ap.parse_args()
    budget = args.population * args.generations
    sg_off = args.offspring or args.population
    py_off = args.pymoo_offspring or args.population
    sg_gen = 1 + (budget - args.population) // sg_off
    py_gen = 1 + (budget - args.population) // py_off

    header = (f"{'problem':8} {'pymoo HV':>9} {'sg HV':>9} {'HV ratio':>8} {'pymoo wall':>10} {'sg wall':>8} "
              f"{'wall x':>7} {'pymoo CPU':>9} {'sg CPU':>8} {'CPU x':>6}")
    print(f"NSGA-II, population {args.population}, {budget} evaluations (pymoo: {py_gen} generations of {py_off} "
          f"children; shellgrid: {sg_gen} of {sg_off}), seeds {args.seeds}, reference point 1.1; means over seeds; "
          f"times in seconds, fastest of {args.repeat} per seed (shellgrid: whole process)")
    print(header)
    print("-" * len(header))
    details = []
    for name in args.problems:
        p_hv, p_wall, p_cpu, s_hv, s_wall, s_cpu = [], [], [], [], [], []
        for seed in args.seeds:
            hv, wall, cpu = run_pymoo(name, seed, args.population, py_gen, py_off, args.repeat)
            p_hv.append(hv)
            p_wall.append(wall)
            p_cpu.append(cpu)
            hv, wall, cpu = run_shellgrid(args.shellgrid, name, seed, args.population, sg_gen, sg_off,
                                          args.threads, args.repeat)
            s_hv.append(hv)
            s_wall.append(wall)
            s_cpu.append(cpu)
        m = statistics.mean
        print(f"{name:8} {m(p_hv):9.5f} {m(s_hv):9.5f} {m(s_hv) / m(p_hv):8.4f} {m(p_wall):10.3f} {m(s_wall):8.4f} "
              f"{m(p_wall) / m(s_wall):6.1f}x {m(p_cpu):9.3f} {m(s_cpu):8.4f} {m(p_cpu) / m(s_cpu):5.1f}x")
        details.append(f"{name:8} pymoo HV per seed {' '.join('%.4f' % v for v in p_hv)}; "
                       f"shellgrid {' '.join('%.4f' % v for v in s_hv)}")
    print()
    print("\n".join(details))


if __name__ == "__main__":
    main()
