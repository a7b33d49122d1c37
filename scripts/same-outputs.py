#!/usr/bin/env python3
"""Checks that two builds of t2r give the same answers on everything the project ships.

    scripts/same-outputs.py OLD_T2R NEW_T2R [--work DIR] [--quick]

Runs the same commands with both binaries from the project root and compares what they print (stdout, stderr, exit
code) byte for byte, and the benchmark results with the time measurements taken out (they differ from run to run):

  - `t2r validate` (text and --json) on every shipped plan with its domain and task, and on the test fixtures;
  - `t2r plan --json` (A* with LM-cut, and greedy search) on every shipped PDDL problem, with a node limit;
  - `t2r domain check` on every shipped domain, `t2r llm parse --json` on the shipped plans;
  - `t2r bench` on the shipped suites (oracle backend, every method unless --quick, fixed seed): journal records
    (sorted), results.json and report.md with the seconds removed.

Exit 0 when everything is the same, 1 with the first differences listed, 2 on bad usage. Meant for restructuring
that must not change behaviour: build the old commit elsewhere (e.g. `git worktree add ../old HEAD~1`) and compare.
"""
import argparse
import concurrent.futures
import json
import os
import pathlib
import re
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent

# Keys whose values are measurements of time or of the machine (peak memory depends on the binary too), not answers.
TIMING_KEY = re.compile(r"(seconds|_ms|_time|time_|elapsed|duration|per_second|date|host|started|finished|memory)",
                        re.I)
# In text: durations, rates, percentages, and the report's time columns (seconds with four decimals; the rates and
# SPL have two).
TIMING_TEXT = re.compile(r"\d+(\.\d+)?\s*(s|ms|episodes/s)\b|\d+(\.\d+)?%|\b\d+\.\d{4}\b")


def shipped_plans():
    """(domain, task, plan) for every shipped plan and fixture, as the same-verdict test pairs them."""
    out = [("tests/fixtures/pddl/blocksworld-domain.pddl", "tests/fixtures/pddl/blocksworld-p01.pddl",
            "tests/fixtures/pddl/blocksworld-p01.plan"),
           ("tests/fixtures/validate/wash.t2r", "tests/fixtures/validate/wash.task",
            "tests/fixtures/validate/wash_apple.plan")]
    for p in sorted((ROOT / "tests/fixtures/validate").glob("*.plan")):
        if p.name != "wash_apple.plan":
            out.append(("tasks/domains/kitchen.t2r", "tasks/kitchen/wash_lettuce.task", str(p.relative_to(ROOT))))
    for folder, domain in (("tasks/kitchen", "tasks/domains/kitchen.t2r"), ("tasks/alfred20", "tasks/domains/kitchen.t2r"),
                           ("tasks/realworld", "tasks/domains/walkplace.t2r")):
        for p in sorted((ROOT / folder).glob("*.plan")):
            task = p.parent / (p.name.split(".")[0] + ".task")
            out.append((domain, str(task.relative_to(ROOT)), str(p.relative_to(ROOT))))
    return out


def pddl_problems():
    out = []
    for folder in sorted((ROOT / "tasks/pddl").iterdir()):
        if not folder.is_dir():
            continue
        for p in sorted(folder.glob("*.pddl")):
            if p.name != "domain.pddl":
                out.append((str((folder / "domain.pddl").relative_to(ROOT)), str(p.relative_to(ROOT))))
    return out


def commands(quick):
    """(name, argv after the binary) pairs; names are stable file names for the outputs."""
    cmds = []
    for i, (d, t, p) in enumerate(shipped_plans()):
        cmds.append((f"validate-{i:03d}", ["validate", d, t, p]))
        cmds.append((f"validate-json-{i:03d}", ["validate", "--json", d, t, p]))
        cmds.append((f"llm-parse-{i:03d}", ["llm", "parse", "--json", d, t, p]))
    for i, (d, p) in enumerate(pddl_problems()):
        # Node limits, not time limits: a search cut by time ends at a different point in every run.
        cmds.append((f"plan-astar-{i:03d}", ["plan", "--json", "--node-limit", "300", d, p]))
        cmds.append((f"plan-greedy-{i:03d}", ["plan", "--json", "--search", "gbfs", "--node-limit", "20000", d, p]))
    for d in sorted((ROOT / "tasks/domains").glob("*.t2r")):
        cmds.append((f"check-{d.stem}", ["domain", "check", str(d.relative_to(ROOT))]))
    return cmds


def all_methods(binary):
    """The method names `t2r bench --help` lists."""
    text = subprocess.run([binary, "bench", "--help"], capture_output=True, text=True).stdout
    names, inside = [], False
    for line in text.splitlines():
        if line.startswith("Methods (--methods):"):
            inside = True
        elif inside and not line.strip():
            break
        elif inside:
            names.append(line.split()[0])
    return ",".join(names)


def scrub_text(text):
    return TIMING_TEXT.sub("#", text)


def scrub_json(value):
    if isinstance(value, dict):
        return {k: scrub_json(v) for k, v in value.items() if not TIMING_KEY.search(k)}
    if isinstance(value, list):
        return [scrub_json(v) for v in value]
    if isinstance(value, str):
        return scrub_text(value)
    return value


def run(binary, argv):
    r = subprocess.run([binary] + argv, cwd=ROOT, capture_output=True, timeout=600)
    return r.stdout, r.stderr, r.returncode


def timed_json(stdout):
    """`t2r plan --json` reports search times: compare the document without them."""
    try:
        return json.dumps(scrub_json(json.loads(stdout)), sort_keys=True).encode()
    except ValueError:
        return scrub_text(stdout.decode(errors="replace")).encode()


def bench_outputs(binary, work, suite, methods):
    out_dir = pathlib.Path(work) / suite
    r = subprocess.run([binary, "bench", "--suite", suite, "--methods", methods, "--llm", "oracle", "--jobs", "2",
                        "--seed", "7", "--quiet", "--out", str(out_dir), "--force"],
                       cwd=ROOT, capture_output=True, timeout=3600)
    files = {"exit": str(r.returncode).encode(), "stderr": scrub_text(r.stderr.decode(errors="replace")).encode()}
    if (out_dir / "journal.jsonl").exists():
        records = [scrub_json(json.loads(line)) for line in (out_dir / "journal.jsonl").read_text().splitlines() if line]
        records.sort(key=lambda x: json.dumps(x, sort_keys=True))
        files["journal"] = "\n".join(json.dumps(x, sort_keys=True) for x in records).encode()
    if (out_dir / "results.json").exists():
        files["results"] = json.dumps(scrub_json(json.loads((out_dir / "results.json").read_text())),
                                      sort_keys=True).encode()
    if (out_dir / "report.md").exists():
        text = (out_dir / "report.md").read_text().replace(str(out_dir), "OUT")
        files["report"] = scrub_text(text).encode()
    return files


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--work", help="where the bench runs write (default: a temporary folder)")
    ap.add_argument("--quick", action="store_true", help="bench with three methods instead of every method")
    a = ap.parse_args()
    for b in (a.old, a.new):
        if not os.access(b, os.X_OK):
            print(f"same-outputs: {b} is not an executable", file=sys.stderr)
            return 2
    old, new = os.path.abspath(a.old), os.path.abspath(a.new)
    cmds = commands(a.quick)
    def compare(item):
        name, argv = item
        o, n = run(old, argv), run(new, argv)
        if argv[0] == "plan":
            o, n = (timed_json(o[0]), o[1], o[2]), (timed_json(n[0]), n[1], n[2])
        return None if o == n else f"{name}: t2r {' '.join(argv)}"

    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        diffs = [d for d in pool.map(compare, cmds) if d]
    methods = "text2reaction,ours-no-online,strips" if a.quick else all_methods(old)
    with tempfile.TemporaryDirectory() as tmp:
        work = pathlib.Path(a.work or tmp)
        for suite in ("alfred20", "realworld", "kitchen51"):
            o = bench_outputs(old, work / "old", suite, methods)
            n = bench_outputs(new, work / "new", suite, methods)
            for key in sorted(set(o) | set(n)):
                if o.get(key) != n.get(key):
                    diffs.append(f"bench {suite}: {key} differs")
    print(f"same-outputs: {len(cmds)} commands and 3 bench suites ({methods}) compared, {len(diffs)} differ")
    for d in diffs[:40]:
        print("  " + d)
    return 1 if diffs else 0


if __name__ == "__main__":
    sys.exit(main())
