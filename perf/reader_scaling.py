#!/usr/bin/env python3
"""Whether each reader's whole-command time grows linearly with its input (docs/performance.md, "Reader scaling").

For every kind of file a user hands to `t2r` (a state file, an LLM reply, a plan, a native task, a PDDL problem on
one line, a scene) this generates an input of n units and one of 4n units in a temporary folder, runs the command a
user would run on it --repeat times and prints the median wall time of each and their ratio as a Markdown table.
A ratio near 4 is linear; near 16 is quadratic. Inputs with many bad names are included, since every finding costs
a suggestion search and a source excerpt. The exit code of a command is shown (most inputs are refused or the plan
fails: reading is what is timed). Exit 1 when a ratio is above --max-ratio (default 8), else 0.

  python3 perf/reader_scaling.py --t2r build/tools/t2r [--scale 1.0] [--repeat 3] [--max-ratio 8]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
KITCHEN = os.path.join(ROOT, "tasks", "domains", "kitchen.t2r")
LETTUCE = os.path.join(ROOT, "tasks", "kitchen", "wash_lettuce.task")
GRIPPER = os.path.join(ROOT, "tasks", "pddl", "gripper", "domain.pddl")


def state_atoms(n):
    # One comment, at the top: a reader that searched the rest of the file for the next comment on every line was
    # quadratic here.
    lines = ["# the lettuce is in the fridge, again and again"]
    lines += ["in(Lettuce, Fridge), dirty(Lettuce)" if i % 2 else "handempty" for i in range(n)]
    return "\n".join(lines) + "\n"


def state_unknown(n):
    return "\n".join(f"in(Lettuce{i}, Fridge)" for i in range(n)) + "\n"


def reply_prose(n):
    prose = "\n".join(f"Step {i}: the robot should think about the fridge and the lettuce, item {i}." for i in range(n))
    return prose + "\nFinal plan:\n1. Open(Fridge)\n2. Pick(Lettuce, Fridge)\n"


def reply_steps(n):
    return "Plan:\n" + "\n".join(f"{i + 1}. Pick(Lettuce, Fridge)" for i in range(n)) + "\n"


def plan_paper(n):
    return "\n".join("Open(Fridge)" if i % 2 == 0 else "Close(Fridge)" for i in range(n)) + "\n"


def plan_unknown(n):
    return "\n".join(f"Grab(Lettuce{i}, Fridge)" for i in range(n)) + "\n"


def native_task_init(n):
    with open(LETTUCE) as f:
        base = f.read()
    extra = "\n".join("  in(Apple, CounterTop)" for _ in range(n))
    return base.replace("init\n", "init\n" + extra + "\n", 1)


def pddl_one_line(n):
    objs = " ".join(f"ball{i}" for i in range(n))
    init = " ".join(f"(at ball{i} rooma)" for i in range(n))
    return (f"(define (problem p) (:domain gripper) (:objects rooma roomb - room left right - gripper {objs} - ball) "
            f"(:init (at-robby rooma) (free left) (free right) {init}) (:goal (at ball0 roomb)))\n")


def pddl_unknown_preds(n):
    init = " ".join(f"(heavy{i} ball0)" for i in range(n))
    return (f"(define (problem p) (:domain gripper) (:objects rooma roomb - room left right - gripper ball0 - ball) "
            f"(:init (at-robby rooma) (free left) (free right) {init}) (:goal (at ball0 roomb)))\n")


def scene_obstacles(n):
    # The walkplace robot in one hall with n boxes in rows of 100, clear of its start.
    with open(os.path.join(ROOT, "tasks", "scenes", "walkplace.json")) as f:
        robot = json.load(f)["robot"]
    obstacles = [{"name": f"Box{i}", "polygon": [[x, y], [x + 0.5, y], [x + 0.5, y + 0.5], [x, y + 0.5]]}
                 for i in range(n) for x, y in [(3 + (i % 100) * 1.0, 1 + (i // 100) * 1.0)]]
    side = 3 + (n // 100 + 1) * 1.0
    return json.dumps({"scene": "boxes", "rooms": [{"name": "Hall", "polygon": [[0, 0], [104, 0], [104, side], [0, side]]}],
                       "obstacles": obstacles, "robot": robot})


def scene_unknown_keys(n):
    doc = {"scene": "s", "rooms": [{"name": "A", "polygon": [[0, 0], [1, 0], [1, 1], [0, 1]]}]}
    for i in range(n):
        doc[f"extra{i}"] = i
    return json.dumps(doc)


# name, units in the first input, generator, file name, command (FILE is the generated file)
CASES = [
    ("state file, true atoms", 200000, state_atoms, "s.state",
     ["validate", KITCHEN, LETTUCE, "EMPTY", "--from-state", "FILE", "--no-motion"]),
    ("state file, unknown objects", 50000, state_unknown, "s.state",
     ["validate", KITCHEN, LETTUCE, "EMPTY", "--from-state", "FILE", "--no-motion"]),
    ("LLM reply, prose before the plan", 100000, reply_prose, "r.txt",
     ["llm", "parse", KITCHEN, LETTUCE, "FILE", "--no-motion"]),
    ("LLM reply, numbered steps", 20000, reply_steps, "r.txt",
     ["llm", "parse", KITCHEN, LETTUCE, "FILE", "--no-motion"]),
    ("plan, paper notation", 500000, plan_paper, "p.plan", ["validate", KITCHEN, LETTUCE, "FILE", "--no-motion"]),
    ("plan, unknown operations", 40000, plan_unknown, "p.plan", ["validate", KITCHEN, LETTUCE, "FILE", "--no-motion"]),
    ("native task, repeated init atoms", 50000, native_task_init, "t.task",
     ["validate", KITCHEN, "FILE", "EMPTY", "--no-motion"]),
    ("PDDL problem on one line", 50000, pddl_one_line, "p.pddl", ["validate", GRIPPER, "FILE", "EMPTY"]),
    ("PDDL problem, unknown predicates on one line", 40000, pddl_unknown_preds, "p.pddl",
     ["validate", GRIPPER, "FILE", "EMPTY"]),
    ("scene, obstacles", 5000, scene_obstacles, "s.json", ["scene", "check", "FILE"]),
    ("scene, unknown keys", 40000, scene_unknown_keys, "s.json", ["scene", "check", "FILE"]),
]


def timed(cmd):
    started = time.monotonic()
    rc = subprocess.call(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.monotonic() - started, rc


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--t2r", default=os.path.join(ROOT, "build", "tools", "t2r"))
    ap.add_argument("--scale", type=float, default=1.0, help="multiplies every case's size")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--max-ratio", type=float, default=8.0)
    args = ap.parse_args()
    if not os.access(args.t2r, os.X_OK):
        print(f"reader_scaling.py: {args.t2r} is not an executable t2r", file=sys.stderr)
        return 2
    print("| input | n | 4n | size at 4n | exit | median wall, n | median wall, 4n | ratio |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    worst = 0.0
    with tempfile.TemporaryDirectory() as tmp:
        empty = os.path.join(tmp, "empty.plan")
        open(empty, "w").close()
        for name, units, make, file_name, command in CASES:
            n = max(1, int(units * args.scale))
            walls = []
            for size in (n, 4 * n):
                path = os.path.join(tmp, file_name)
                with open(path, "w") as f:
                    f.write(make(size))
                cmd = [args.t2r] + [path if a == "FILE" else empty if a == "EMPTY" else a for a in command]
                runs = [timed(cmd) for _ in range(args.repeat)]
                walls.append(statistics.median(w for w, _ in runs))
                rc = runs[-1][1]
                bytes_at = os.path.getsize(path)
            ratio = walls[1] / walls[0] if walls[0] > 0 else float("inf")
            worst = max(worst, ratio)
            print(f"| {name} | {n:,} | {4 * n:,} | {bytes_at / 1e6:.1f} MB | {rc} | {walls[0]:.2f} s | {walls[1]:.2f} s "
                  f"| {ratio:.1f} |", flush=True)
    return 1 if worst > args.max_ratio else 0


if __name__ == "__main__":
    sys.exit(main())
