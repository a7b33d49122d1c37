#!/usr/bin/env python3
"""Whole-process time and peak memory of reading a large problem (docs/performance.md, "Large problems").

Generates gripper problems with n balls (850,000 balls is a 50 MB file) in a temporary folder and runs, as a user
would, `t2r validate` of a one-step plan (which must read the whole problem and check the goal of n literals) and
`t2r plan --time-limit` (which must stop at the limit while reading or grounding). With --val, VAL's `Validate` checks
the same plan on the same files, its runs alternating with those of `t2r validate` so that both see the same machine.
Each command runs --repeat times; the median wall time and the median peak resident memory (from wait4) are printed as
a Markdown table, with the ratio of t2r's median time to VAL's.

  python3 perf/large_problem.py --t2r build/tools/t2r [--val PATH/Validate] [--balls 100000,850000] [--repeat 5]
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
DOMAIN = os.path.join(ROOT, "tasks", "pddl", "gripper", "domain.pddl")


def write_problem(path, n):
    with open(path, "w") as f:
        f.write("(define (problem gripper-large) (:domain gripper)\n (:objects rooma roomb - room left right - gripper\n")
        f.write(" ".join(f"ball{i}" for i in range(1, n + 1)))
        f.write(" - ball)\n (:init (at-robby rooma) (free left) (free right)\n")
        f.write("\n".join(f"  (at ball{i} rooma)" for i in range(1, n + 1)))
        f.write(")\n (:goal (and\n")
        f.write("\n".join(f"  (at ball{i} roomb)" for i in range(1, n + 1)))
        f.write(")))\n")


def run(cmd):
    """Wall seconds, peak resident MB and exit code of one run."""
    started = time.monotonic()
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.monotonic() - started
    return wall, usage.ru_maxrss / 1024.0, os.waitstatus_to_exitcode(status)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--t2r", default=os.path.join(ROOT, "build", "tools", "t2r"))
    ap.add_argument("--balls", default="100000,850000", help="comma-separated problem sizes")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--time-limit", type=float, default=3.0, help="the limit given to `t2r plan`")
    ap.add_argument("--val", help="VAL's Validate, run beside `t2r validate` (optional)")
    args = ap.parse_args()
    print("| balls | file | command | exit | wall (median) | peak memory (median) | t2r / VAL |")
    print("|---:|---:|---|---:|---:|---:|---:|")

    def row(n, size_mb, label, runs, ratio=""):
        codes = sorted({r[2] for r in runs})
        print(f"| {n:,} | {size_mb:.1f} MB | `{label}` | {','.join(map(str, codes))} | "
              f"{statistics.median(r[0] for r in runs):.2f} s | "
              f"{statistics.median(r[1] for r in runs):,.0f} MB | {ratio} |", flush=True)

    with tempfile.TemporaryDirectory() as tmp:
        plan = os.path.join(tmp, "move.plan")
        with open(plan, "w") as f:
            f.write("(move rooma roomb)\n")
        for n in (int(x) for x in args.balls.split(",")):
            problem = os.path.join(tmp, f"gripper-{n}.pddl")
            write_problem(problem, n)
            size_mb = os.path.getsize(problem) / 1e6
            validate = [args.t2r, "validate", DOMAIN, problem, plan]
            mine, val = [], []
            for _ in range(args.repeat):
                mine.append(run(validate))
                if args.val:
                    val.append(run([args.val, DOMAIN, problem, plan]))
            ratio = ""
            if args.val:
                ratio = f"{statistics.median(r[0] for r in mine) / statistics.median(r[0] for r in val):.2f}"
            row(n, size_mb, "t2r validate, 1-step plan", mine, ratio)
            if args.val:
                row(n, size_mb, "VAL Validate, 1-step plan", val)
            limited = [args.t2r, "plan", DOMAIN, problem, "--time-limit", f"{args.time_limit:g}"]
            row(n, size_mb, f"t2r plan --time-limit {args.time_limit:g}", [run(limited) for _ in range(args.repeat)])
    print(f"\n(n = {args.repeat} runs per row; {args.t2r})", file=sys.stderr)


if __name__ == "__main__":
    main()
