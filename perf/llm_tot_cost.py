#!/usr/bin/env python3
"""What Tree-of-Thought costs against Text2Reaction through an OpenAI-compatible server (docs/performance.md).

The paper says ToT needs about 15x the calls and 10x the time of Text2Reaction. This measures both on a kitchen51
subset: the oracle backend answers every prompt once (recorded with --cache), then the loopback server
tests/llm_server.py serves those replies with a fixed latency per request, standing in for a model, and
`t2r bench --llm openai` runs each method against it, one episode at a time.

  python3 perf/llm_tot_cost.py --t2r build/tools/t2r [--latency 0.05] [--shard 1/5] [--repeat 3]

Prints, per method, the median wall time over the repetitions and the LLM calls, then the ratios.
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def bench(t2r, out, methods, shard, llm_args):
    cmd = [t2r, "bench", "--suite", "kitchen51", "--methods", methods, "--out", out, "--force", "--jobs", "1",
           "--quiet"] + (["--shard", shard] if shard else []) + llm_args
    started = time.monotonic()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, cwd=ROOT)
    seconds = time.monotonic() - started
    calls = episodes = 0
    with open(os.path.join(out, "journal.jsonl"), encoding="utf-8") as f:
        for line in f:
            if line.strip():
                e = json.loads(line)
                calls += e["llm_calls"]
                episodes += 1
                if e.get("external_error"):
                    sys.exit(f"episode {e['method']} {e['variant']} failed: {e['end_reason']}")
    return seconds, calls, episodes


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--t2r", required=True, help="the t2r binary")
    ap.add_argument("--latency", type=float, default=0.05, help="seconds the server waits per request")
    ap.add_argument("--shard", default="1/5", help="the kitchen51 subset, as t2r bench --shard k/n")
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    t2r = os.path.abspath(args.t2r)
    tmp = tempfile.mkdtemp(prefix="t2r_tot_cost_")
    server = None
    try:
        cache = os.path.join(tmp, "cache")
        # The whole suite is recorded: a shard of one method's episodes is not the same shard of two methods'.
        bench(t2r, os.path.join(tmp, "record"), "text2reaction,tot", None, ["--llm", "oracle", "--cache", cache])
        env = dict(os.environ, NO_PROXY="127.0.0.1", no_proxy="127.0.0.1")
        server = subprocess.Popen([sys.executable, os.path.join(ROOT, "tests", "llm_server.py"), "--port", "0",
                                   "--replies", cache, "--latency", str(args.latency), "--exit-on-stdin-eof"],
                                  stdin=subprocess.PIPE, stdout=subprocess.PIPE, env=env, text=True)
        port = server.stdout.readline().split()[1]
        os.environ.update(NO_PROXY="127.0.0.1", no_proxy="127.0.0.1")
        llm = ["--llm", "openai", "--base-url", f"http://127.0.0.1:{port}/v1", "--model", "loopback"]
        results = {}
        for method in ("text2reaction", "tot"):
            times = []
            for _ in range(args.repeat):
                seconds, calls, episodes = bench(t2r, os.path.join(tmp, method), method, args.shard, llm)
                times.append(seconds)
            results[method] = (statistics.median(times), calls, episodes)
            print(f"{method:14} {episodes} episodes  {calls:5} calls  median {results[method][0]:.2f} s "
                  f"(runs: {', '.join(f'{t:.2f}' for t in times)})")
        t, tot = results["text2reaction"], results["tot"]
        print(f"ToT / Text2Reaction: {tot[1] / t[1]:.1f}x the calls, {tot[0] / t[0]:.1f}x the wall time "
              f"(latency {args.latency * 1000:.0f} ms per request, kitchen51 shard {args.shard})")
    finally:
        if server:
            server.stdin.close()
            server.wait(timeout=10)
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
