#!/usr/bin/env python3
"""Runs every libFuzzer target with the shipped seed corpora and prints a table of the run (docs/testing.md).

    scripts/fuzz.py [--build build-fuzz] (--seconds S | --runs N) [--targets native,pddl,...] [--jobs J] [--out DIR]
                    [--max-len BYTES]

Build the targets first (docs/testing.md, "Fuzzing"). --seconds S is the total time, shared equally by the targets;
--runs N runs each target for N executions instead. Each target starts from tests/fuzz/corpus/<target>/ (read only)
and keeps what it finds in DIR/corpus/<target>/; crashes, timeouts and out-of-memory inputs go to DIR/artifacts/.
Every run uses -timeout=10 (a hang) and -rss_limit_mb=2048 (an OOM). Inputs are at most --max-len bytes (4096, as
libFuzzer's default when no seed is larger, so every target runs alike; 0 lets libFuzzer take the largest seed's size).
--runs 0 --max-len 0 replays DIR's corpus and the seeds, each whole, once (on another build, e.g. the ASan one).
Exit 0 when no target found anything, 1 when one did (the table says which input), 2 on bad usage.
"""
import argparse
import concurrent.futures
import os
import pathlib
import re
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
TARGETS = ["native", "pddl", "plan", "scene", "reply", "state"]


def run_target(binary, name, out, limit_args):
    corpus = out / "corpus" / name
    corpus.mkdir(parents=True, exist_ok=True)
    artifacts = out / "artifacts"
    artifacts.mkdir(parents=True, exist_ok=True)
    log = out / f"{name}.log"
    cmd = [str(binary), *limit_args, "-timeout=10", "-rss_limit_mb=2048", "-print_final_stats=1",
           f"-artifact_prefix={artifacts}/{name}-", str(corpus), str(ROOT / "tests" / "fuzz" / "corpus" / name)]
    started = time.monotonic()
    with open(log, "w") as f:
        rc = subprocess.call(cmd, stdout=f, stderr=subprocess.STDOUT, cwd=ROOT)
    seconds = time.monotonic() - started
    text = log.read_text(errors="replace")
    execs = re.findall(r"stat::number_of_executed_units:\s*(\d+)", text)
    cov = re.findall(r"cov: (\d+)", text)
    found = sorted(p.name for p in artifacts.glob(f"{name}-*"))
    return {"target": name, "rc": rc, "seconds": seconds, "execs": int(execs[-1]) if execs else 0,
            "cov": int(cov[-1]) if cov else 0, "found": found, "log": str(log)}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=str(ROOT / "build-fuzz"))
    limit = ap.add_mutually_exclusive_group(required=True)
    limit.add_argument("--seconds", type=float, help="total time, shared by the targets")
    limit.add_argument("--runs", type=int, help="executions per target")
    ap.add_argument("--targets", default=",".join(TARGETS))
    ap.add_argument("--jobs", type=int, default=1, help="targets run at the same time")
    ap.add_argument("--out", default=str(ROOT / "build-fuzz" / "fuzz-run"))
    ap.add_argument("--max-len", type=int, default=4096, help="longest input in bytes (0: libFuzzer's guess)")
    args = ap.parse_args()
    if args.max_len < 0 or (args.runs is not None and args.runs < 0) or (args.seconds is not None and args.seconds <= 0):
        print("fuzz.py: --runs and --max-len must not be negative, --seconds must be positive", file=sys.stderr)
        return 2
    names = [t for t in args.targets.split(",") if t]
    unknown = [t for t in names if t not in TARGETS]
    if unknown:
        print(f"fuzz.py: unknown target {unknown[0]!r}: expected one of {', '.join(TARGETS)}", file=sys.stderr)
        return 2
    binaries = {t: pathlib.Path(args.build) / "tests" / "fuzz" / f"fuzz_{t}" for t in names}
    missing = [str(b) for b in binaries.values() if not b.exists()]
    if missing:
        print(f"fuzz.py: {missing[0]} does not exist: build the fuzz targets first (docs/testing.md)", file=sys.stderr)
        return 2
    out = pathlib.Path(args.out)
    if args.seconds is not None:
        per = max(1, int(args.seconds * max(1, args.jobs) / len(names)))
        limit_args = [f"-max_total_time={per}"]
    else:
        limit_args = [f"-runs={args.runs}"]
    if args.max_len > 0:
        limit_args.append(f"-max_len={args.max_len}")
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        results = list(pool.map(lambda t: run_target(binaries[t], t, out, limit_args), names))
    print("| target | executions | executions/s | coverage (edges) | findings |")
    print("|---|---:|---:|---:|---|")
    bad = False
    for r in results:
        findings = ", ".join(r["found"]) if r["found"] else ("none" if r["rc"] == 0 else f"exit {r['rc']}, see {r['log']}")
        bad = bad or bool(r["found"]) or r["rc"] != 0
        rate = r["execs"] / r["seconds"] if r["seconds"] > 0 else 0
        print(f"| `fuzz_{r['target']}` | {r['execs']:,} | {rate:,.0f} | {r['cov']:,} | {findings} |")
    print(f"\n({' '.join(limit_args)}, -timeout=10 -rss_limit_mb=2048, {args.build}, out {out})", file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
