#!/usr/bin/env python3
"""IPC coverage of t2r: which domains of Fast Downward's benchmark collection t2r reads, solves and validates.

Runs `t2r` over a local checkout of the public collection aibasel/downward-benchmarks (one folder per domain; the
collection is never downloaded here). For the first N problem files of every domain folder (sorted by name; files
whose name contains "domain" are domain files), each with its domain file (`domain.pddl`, or a per-problem one:
`domain_<problem>`, `domain-<problem>`, `<problem stem>-domain.pddl`, `pNN-domain.pddl`), it

  1. checks that t2r reads the pair: `t2r validate DOMAIN PROBLEM EMPTY_PLAN --no-motion` (exit 2 = the files do not
     parse; the diagnostics `file:line:col: error[E155]: ...` name the construct t2r does not support),
  2. plans optimally: `t2r plan DOMAIN PROBLEM --time-limit T --memory-limit M -o PLAN --force --json --no-motion`
     (A* with LM-cut),
  3. when that did not solve it, plans satisficing: the same with `--search gbfs --heuristic ff,lmcount`,
  4. validates every plan found with `t2r validate DOMAIN PROBLEM PLAN --no-motion` (exit 0 = valid) and, with
     --val, with VAL (`Validate DOMAIN PROBLEM PLAN`, "Plan valid" on success, "Final value: N" is its cost): a
     cross-check; a disagreement on validity or on the cost is marked loudly.

Every run has a hard wall-clock timeout of T + 30 s (a killed run is "timeout") and an address-space limit of
2*M + 2048 MB as a safety net. t2r is copied to a temporary directory at the start and the copy is run, so that a
rebuild of --t2r during the run does not mix versions (--no-snapshot runs --t2r itself; the header says when the
binary changed during the run). Plan files go to the same temporary directory, removed at the end. Only one process
runs at a time. Progress goes to standard error.

  python3 perf/ipc_coverage.py --benchmarks /work/ext/downward-benchmarks --t2r build/tools/t2r
      [--instances 3] [--time-limit 20] [--memory-limit 4000] [--val PATH] [--domains a,b,...]
      [--out-md F] [--out-json F] [--no-snapshot]

Without --out-md the Markdown goes to standard output. The Markdown starts with the command, the date, `t2r
--version`, the limits and the totals (domains parsed fully / partly / not at all, instances solved), then one row per
domain folder (the header also gives the sha256 prefix and modification time of the binary that was run):

  domain             the folder name (a folder without problem files but with domain subfolders, such as
                     unofficial-reformulations, contributes one row per subfolder: `parent/sub`)
  tried              how many problem files were tried (at most --instances)
  parsed             how many of them t2r read (step 1 exited 0 or 1)
  solved optimal     how many A* + LM-cut solved within the limits, with the plan costs in problem order; unsolved
                     ones are counted by outcome (time-limit, memory-limit, unsolvable, timeout, error, crash)
  solved satisficing how many of those that A* did not solve GBFS (h_FF, landmark count) solved, with costs and
                     outcomes as above; "-" when there was nothing to try
  validated          plans that `t2r validate` accepts / plans found, then the same for VAL (or "-" without --val);
                     DISAGREE lists the problems where t2r and VAL differ on validity or cost
  unsupported        the features named by the parse diagnostics, condensed (`or`, `exists`, `forall`, `imply`,
                     `:derived`, `numeric fluents`, a requirement such as `:derived-predicates`, ...); a parse error
                     that is not E155 is shown as its code and message (`E201 duplicate type`)

Crashes (an exit code other than 0/1/2, or a signal) and disagreements are also listed below the table with their
command lines. The JSON file holds every run: command, exit code, status, cost, plan length, wall time, the first
diagnostic line and all diagnostics of the parse step.
"""
import argparse
import datetime
import hashlib
import json
import os
import re
import resource
import shlex
import shutil
import signal
import subprocess
import sys
import tempfile
import time

DIAG_RE = re.compile(r"^(?:(?P<file>.*?):(?P<line>\d+):(?P<col>\d+): )?(?P<sev>error|warning)\[(?P<code>[EW]\d+)\]: "
                     r"(?P<msg>.*)$")
NUMERIC_EFFECTS = {"increase", "decrease", "assign", "scale-up", "scale-down"}
REQUIREMENT_FEATURE = {}  # requirements are shown as themselves (`:derived-predicates`)


def log(msg):
    print(msg, file=sys.stderr, flush=True)


# ---------------------------------------------------------------------------------------------------------------
# The collection


def is_domain_file(name):
    return "domain" in name.lower()


def pddl_files(folder):
    try:
        return sorted(f for f in os.listdir(folder) if f.lower().endswith(".pddl") and
                      os.path.isfile(os.path.join(folder, f)))
    except OSError:
        return []


def domain_folders(root):
    """(name, path) of every domain folder: a folder with .pddl files, or the subfolders of one without any."""
    out = []
    for entry in sorted(os.listdir(root)):
        path = os.path.join(root, entry)
        if entry.startswith(".") or not os.path.isdir(path):
            continue
        if pddl_files(path):
            out.append((entry, path))
            continue
        for sub in sorted(os.listdir(path)):
            sp = os.path.join(path, sub)
            if not sub.startswith(".") and os.path.isdir(sp) and pddl_files(sp):
                out.append((f"{entry}/{sub}", sp))
    return out


def find_domain_file(folder, problem, files):
    """The domain file of `problem`: a per-problem one when it exists, else domain.pddl (None: none found)."""
    stem = problem[:-len(".pddl")]
    candidates = [f"domain_{problem}", f"domain-{problem}", f"{stem}-domain.pddl", f"{stem}_domain.pddl",
                  f"{stem.split('-')[0]}-domain.pddl", f"{stem.split('_')[0]}-domain.pddl", "domain.pddl"]
    present = set(files)
    for c in candidates:
        if c in present:
            return c
    domains = [f for f in files if is_domain_file(f)]
    return domains[0] if len(domains) == 1 else None


# ---------------------------------------------------------------------------------------------------------------
# Running commands


class Runner:
    def __init__(self, t2r, time_limit, memory_limit):
        self.t2r = t2r  # the path shown in commands
        self.exe = t2r  # the file run: a snapshot of t2r (see snapshot())
        self.hard_timeout = time_limit + 30
        self.as_limit = (2 * memory_limit + 2048) * 1024 * 1024 if memory_limit > 0 else None
        self.crashes = []

    def _limits(self):
        if self.as_limit:
            resource.setrlimit(resource.RLIMIT_AS, (self.as_limit, self.as_limit))

    def run(self, argv, timeout=None):
        """Runs argv; returns dict(cmd, rc, signal, timeout, wall, stdout, stderr)."""
        timeout = timeout or self.hard_timeout
        run_argv = list(argv)
        if argv[0] == self.t2r:
            run_argv[0] = self.exe
            if self.exe == self.t2r:
                self._wait_for_binary()
        for attempt in range(10):
            start = time.monotonic()
            try:
                p = subprocess.Popen(run_argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, stdin=subprocess.DEVNULL,
                                     start_new_session=True, preexec_fn=self._limits)
            except OSError as e:  # the binary is being relinked (ETXTBSY, ENOENT): wait and retry
                log(f"    cannot start {argv[0]}: {e}; retrying in 5 s")
                time.sleep(5)
                continue
            timed_out = False
            try:
                out, err = p.communicate(timeout=timeout)
            except subprocess.TimeoutExpired:
                timed_out = True
                try:
                    os.killpg(p.pid, signal.SIGKILL)
                except OSError:
                    p.kill()
                out, err = p.communicate()
            wall = time.monotonic() - start
            rc = p.returncode
            return {"cmd": shlex.join(argv), "rc": rc, "signal": -rc if rc < 0 and not timed_out else None,
                    "timeout": timed_out, "wall": round(wall, 3), "stdout": out.decode("utf-8", "replace"),
                    "stderr": err.decode("utf-8", "replace")}
        return {"cmd": shlex.join(argv), "rc": None, "signal": None, "timeout": False, "wall": 0.0, "stdout": "",
                "stderr": f"could not start {argv[0]}"}

    def snapshot(self, folder):
        """Copies t2r to folder and runs the copy from now on, so that a rebuild during the run changes nothing."""
        self._wait_for_binary()
        time.sleep(1)  # let a relink that is just finishing finish
        dst = os.path.join(folder, "t2r")
        shutil.copy2(self.t2r, dst)
        self.exe = dst
        return file_identity(dst)

    def _wait_for_binary(self):
        for _ in range(60):
            if os.path.isfile(self.t2r) and os.access(self.t2r, os.X_OK):
                return
            log(f"    {self.t2r} is missing (being relinked?); waiting")
            time.sleep(5)

    def note_crash(self, res, what):
        """True (and recorded) when a t2r run exited other than 0/1/2 or by a signal."""
        if res["timeout"]:
            return False
        if res["rc"] is None or res["rc"] < 0 or res["rc"] not in (0, 1, 2):
            desc = f"signal {-res['rc']}" if res["rc"] is not None and res["rc"] < 0 else f"exit {res['rc']}"
            self.crashes.append({"what": what, "cmd": res["cmd"], "exit": desc,
                                 "stderr_tail": res["stderr"][-600:]})
            log(f"    CRASH ({desc}): {res['cmd']}")
            return True
        return False


# ---------------------------------------------------------------------------------------------------------------
# Diagnostics


def diagnostics(stderr):
    out = []
    for line in stderr.splitlines():
        m = DIAG_RE.match(line.strip())
        if m:
            out.append({"line": line.strip(), "severity": m["sev"], "code": m["code"], "message": m["msg"]})
    return out


def feature_name(code, msg):
    """A short name of what an error diagnostic rejects."""
    low = msg.lower()
    if code == "E155":
        m = re.match(r"requirement '([^']+)'", msg)
        if m:
            return REQUIREMENT_FEATURE.get(m[1].lower(), m[1].lower())
        m = re.match(r"function '[^']+' is changed by an action", msg)
        if m:
            return "numeric fluents"
        if "functions of type" in low:
            return "object fluents"
        if ":metric" in low:
            return "metric other than total-cost"
        if "timed initial literals" in low:
            return "timed initial literals"
        if "either" in low and ":types" in low:
            return "either in :types"
        if "'when' inside a 'when'" in low:
            return "nested when"
        if "conditional costs" in low:
            return "conditional costs"
        if "action costs inside" in low:
            return "costs in forall/when"
        if low.startswith("only '(increase") or low.startswith("only a number or one function"):
            return "cost expressions"
        if "'not' in the goal" in low:
            return "complex not in goal"
        m = re.match(r"'(:[\w-]+)' is not supported", msg)
        if m:
            return m[1].lower()
        m = re.match(r"a negated '([^']+)'", msg)
        if m:
            w = m[1].lower()
            return "not (and ...)" if w == "and" else w
        m = re.match(r"'([^']+)' (?:in|inside) ", msg)
        if m:
            w = m[1].lower()
            return "numeric fluents" if w in NUMERIC_EFFECTS else w
        m = re.search(r"'([^']+)'", msg)
        if m:
            return m[1].lower()
        return msg[:40]
    # Not E155: the code and the message without names and details.
    short = re.sub(r"\s*'[^']*'", "", msg).split(":")[0].split("(")[0].strip()
    return f"{code} {short[:40]}"


def features_of(diags):
    feats = []
    for d in diags:
        if d["severity"] != "error":
            continue
        f = feature_name(d["code"], d["message"])
        if f not in feats:
            feats.append(f)
    return feats


# ---------------------------------------------------------------------------------------------------------------
# One instance


def plan_status(res):
    if res["timeout"]:
        return "timeout"
    if res["rc"] is None or res["rc"] < 0 or res["rc"] not in (0, 1, 2):
        return "crash"
    try:
        doc = json.loads(res["stdout"])
    except ValueError:
        doc = None
    if doc and isinstance(doc, dict) and "status" in doc:
        return doc["status"]
    return {0: "solved", 1: "unsolved", 2: "error"}[res["rc"]]


def run_plan(runner, args, dom, prob, plan_file, satisficing):
    argv = [args.t2r, "plan", dom, prob]
    if satisficing:
        argv += ["--search", "gbfs", "--heuristic", "ff,lmcount"]
    argv += ["--time-limit", str(args.time_limit), "--memory-limit", str(args.memory_limit), "-o", plan_file,
             "--force", "--json", "--no-motion"]
    res = runner.run(argv)
    crashed = runner.note_crash(res, "plan --search gbfs" if satisficing else "plan (astar lmcut)")
    status = "crash" if crashed else plan_status(res)
    out = {"cmd": res["cmd"], "rc": res["rc"], "status": status, "wall": res["wall"], "cost": None,
           "plan_length": None, "t2r_seconds": None, "message": None, "diagnostics": []}
    try:
        doc = json.loads(res["stdout"])
        out["cost"] = doc.get("cost")
        out["plan_length"] = len(doc.get("plan") or []) if status == "solved" else None
        out["t2r_seconds"] = doc.get("total_seconds")
        out["message"] = doc.get("message")
        out["reason"] = doc.get("reason")
        out["diagnostics"] = [f"{d.get('severity')}[{d.get('code')}]: {d.get('message')}"
                              for d in doc.get("diagnostics") or []][:10]
    except (ValueError, AttributeError):
        out["stderr_tail"] = res["stderr"][-600:]
    if status == "solved" and not os.path.isfile(plan_file):
        out["status"] = "solved-no-plan-file"
    return out


def validate(runner, args, dom, prob, plan_file, cost):
    v = {}
    res = runner.run([args.t2r, "validate", dom, prob, plan_file, "--no-motion"])
    runner.note_crash(res, "validate")
    v["t2r"] = {"cmd": res["cmd"], "rc": res["rc"], "valid": res["rc"] == 0 and not res["timeout"],
                "timeout": res["timeout"], "first_line": (res["stdout"] + res["stderr"]).strip().split("\n")[0][:300]}
    if args.val:
        r = runner.run([args.val, dom, prob, plan_file], timeout=runner.hard_timeout)
        text = r["stdout"] + r["stderr"]
        m = re.search(r"Final value:\s*([-\d.eE+]+)", text)
        val_cost = float(m[1]) if m else None
        valid = "Plan valid" in text and not r["timeout"]
        lines = [ln.strip() for ln in text.splitlines() if ln.strip() and not ln.startswith("Checking plan")]
        first = " | ".join(lines[:4]) if not valid else "Plan valid" + (f", value {val_cost:g}" if m else "")
        v["val"] = {"cmd": r["cmd"], "rc": r["rc"], "valid": valid, "timeout": r["timeout"], "cost": val_cost,
                    "first_line": first[:300]}
        disagree = []
        if valid != v["t2r"]["valid"]:
            m2 = re.search(r"Problem in (domain|problem) definition|Type problem|Bad plan description|Errors?:", text)
            why = f": VAL did not read the files ('{m2[0]}')" if m2 and not valid else ""
            disagree.append(f"validity (t2r {'valid' if v['t2r']['valid'] else 'invalid'}, "
                            f"VAL {'valid' if valid else 'invalid'}{why})")
        if valid and cost is not None and val_cost is not None and abs(val_cost - cost) > 1e-6:
            disagree.append(f"cost (t2r {cost}, VAL {val_cost:g})")
        v["disagreement"] = "; ".join(disagree) or None
    return v


def run_instance(runner, args, tmp, folder, problem, files, empty_plan):
    inst = {"problem": problem, "domain_file": None}
    dname = find_domain_file(folder, problem, files)
    if dname is None:
        inst["parse"] = {"ok": False, "rc": None, "code": None, "first_diagnostic": "no domain file found",
                         "features": ["no domain file"], "diagnostics": []}
        return inst
    inst["domain_file"] = dname
    dom = os.path.join(folder, dname)
    prob = os.path.join(folder, problem)

    # 1. parse
    res = runner.run([args.t2r, "validate", dom, prob, empty_plan, "--no-motion"])
    crashed = runner.note_crash(res, "parse (validate empty plan)")
    diags = diagnostics(res["stderr"])
    errors = [d for d in diags if d["severity"] == "error" and d["code"] != "E402"]
    ok = res["rc"] in (0, 1) and not res["timeout"] and not crashed
    parse = {"ok": ok, "rc": res["rc"], "cmd": res["cmd"], "wall": res["wall"], "timeout": res["timeout"],
             "code": None, "first_diagnostic": None, "features": [], "diagnostics": []}
    if not ok:
        parse["diagnostics"] = [d["line"] for d in errors][:50]
        parse["first_diagnostic"] = errors[0]["line"] if errors else (res["stderr"].strip().split("\n")[0][:300]
                                                                      if res["stderr"].strip() else None)
        parse["code"] = errors[0]["code"] if errors else None
        parse["features"] = features_of(errors) or (["timeout"] if res["timeout"] else
                                                    ["crash"] if crashed else [f"exit {res['rc']}"])
    inst["parse"] = parse
    if not ok:
        return inst

    # 2. optimal, 3. satisficing
    base = os.path.join(tmp, re.sub(r"[^\w.-]", "_", f"{os.path.basename(folder)}-{problem}"))
    opt_file = base + ".opt.plan"
    inst["optimal"] = run_plan(runner, args, dom, prob, opt_file, False)
    if inst["optimal"]["status"] == "error" and inst["optimal"]["diagnostics"]:
        # read by validate but rejected by plan (e.g. at grounding): show what it says
        inst["plan_error"] = inst["optimal"]["diagnostics"][0]
    plans = []
    if inst["optimal"]["status"] == "solved":
        plans.append(("optimal", opt_file))
    else:
        sat_file = base + ".sat.plan"
        inst["satisficing"] = run_plan(runner, args, dom, prob, sat_file, True)
        if inst["satisficing"]["status"] == "solved":
            plans.append(("satisficing", sat_file))

    # 4. validate
    for kind, pf in plans:
        inst[kind]["validation"] = validate(runner, args, dom, prob, pf, inst[kind]["cost"])
        try:
            os.remove(pf)
        except OSError:
            pass
    return inst


# ---------------------------------------------------------------------------------------------------------------
# Report


def fmt_cost(c):
    return "?" if c is None else str(c)


def summarize_runs(runs):
    """'2/3 (11, 17) · 1 time-limit' from a list of plan run dicts (None entries are skipped)."""
    runs = [r for r in runs if r is not None]
    if not runs:
        return "-"
    solved = [r for r in runs if r["status"] == "solved"]
    s = f"{len(solved)}/{len(runs)}"
    if solved:
        s += " (" + ", ".join(fmt_cost(r["cost"]) for r in solved) + ")"
    other = {}
    for r in runs:
        if r["status"] != "solved":
            other[r["status"]] = other.get(r["status"], 0) + 1
    if other:
        parts = []
        for k, n in sorted(other.items()):
            label = f"**{k.upper()}**" if k in ("crash", "error", "solved-no-plan-file") else k
            parts.append(f"{n} {label}")
        s += " · " + ", ".join(parts)
    return s


def domain_row(d):
    insts = d["instances"]
    tried = len(insts)
    parsed = sum(1 for i in insts if i["parse"]["ok"])
    opt = summarize_runs([i.get("optimal") for i in insts])
    sat = summarize_runs([i.get("satisficing") for i in insts])
    vals = [(i["problem"], i[k]["validation"]) for i in insts for k in ("optimal", "satisficing")
            if k in i and "validation" in i[k]]
    if vals:
        t = sum(1 for _, v in vals if v["t2r"]["valid"])
        cell = f"t2r {t}/{len(vals)}"
        if any("val" in v for _, v in vals):
            cell += f" / VAL {sum(1 for _, v in vals if v['val']['valid'])}/{len(vals)}"
        else:
            cell += " / VAL -"
        if t < len(vals):
            cell += " **T2R REJECTS ITS OWN PLAN**"
        dis = [f"{p}: {v['disagreement']}" for p, v in vals if v.get("disagreement")]
        if dis:
            cell += " **DISAGREE: " + "; ".join(dis) + "**"
    else:
        cell = "-"
    feats = []
    for i in insts:
        for f in i["parse"]["features"]:
            if f not in feats:
                feats.append(f)
        if "plan_error" in i:
            f = "plan: " + i["plan_error"][:60]
            if f not in feats:
                feats.append(f)
    feat_cell = ", ".join(f"`{f}`" for f in feats) if feats else ""
    return f"| {d['domain']} | {tried} | {parsed}/{tried} | {opt} | {sat} | {cell} | {feat_cell} |"


def totals(domains):
    full = partly = none = 0
    t = {"instances": 0, "parsed": 0, "solved_optimal": 0, "solved_satisficing": 0, "plans": 0, "t2r_valid": 0,
         "val_valid": 0, "disagreements": 0}
    for d in domains:
        insts = d["instances"]
        p = sum(1 for i in insts if i["parse"]["ok"])
        if insts and p == len(insts):
            full += 1
        elif p > 0:
            partly += 1
        else:
            none += 1
        t["instances"] += len(insts)
        t["parsed"] += p
        for i in insts:
            if i.get("optimal", {}).get("status") == "solved":
                t["solved_optimal"] += 1
            if i.get("satisficing", {}).get("status") == "solved":
                t["solved_satisficing"] += 1
            for k in ("optimal", "satisficing"):
                v = i.get(k, {}).get("validation")
                if v:
                    t["plans"] += 1
                    t["t2r_valid"] += v["t2r"]["valid"]
                    t["val_valid"] += bool(v.get("val", {}).get("valid"))
                    t["disagreements"] += bool(v.get("disagreement"))
    t.update({"domains": len(domains), "domains_parsed_fully": full, "domains_parsed_partly": partly,
              "domains_parsed_not_at_all": none, "solved": t["solved_optimal"] + t["solved_satisficing"]})
    return t


def markdown(meta, domains, crashes):
    t = meta["totals"]
    lines = [
        f"# t2r coverage of the Fast Downward benchmark collection",
        "",
        f"Command: `{meta['command']}`  ",
        f"Date: {meta['date']}; t2r: `{meta['t2r_version']}` (binary sha256 {meta['t2r_binary']['sha256']}, "
        f"built {meta['t2r_binary']['mtime']}"
        + ("" if meta["t2r_snapshot"] else ", run in place")
        + ("; **the binary was rebuilt during the run**" + ("" if meta["t2r_snapshot"] else
                                                            ": results mix versions")
           if meta["t2r_binary_changed_during_run"] else "")
        + f"); benchmarks: {meta['benchmarks']} "
        f"(commit {meta['benchmarks_commit'] or '?'}); VAL: {meta['val'] or 'not used'}  ",
        f"Limits: first {meta['instances']} problems per domain, --time-limit {meta['time_limit']} s, "
        f"--memory-limit {meta['memory_limit']} MB per plan run (hard kill at {meta['time_limit'] + 30} s); "
        f"wall time of this run {meta['wall_seconds'] / 60:.1f} min  ",
        f"Totals: {t['domains']} domains: parsed fully {t['domains_parsed_fully']}, partly "
        f"{t['domains_parsed_partly']}, not at all {t['domains_parsed_not_at_all']}; "
        f"{t['instances']} instances: {t['parsed']} parsed, solved {t['solved']} "
        f"({t['solved_optimal']} optimal + {t['solved_satisficing']} satisficing only); "
        f"plans valid: t2r {t['t2r_valid']}/{t['plans']}"
        + (f", VAL {t['val_valid']}/{t['plans']}, disagreements {t['disagreements']}" if meta["val"] else "")
        + f"; t2r crashes {len(crashes)}",
        "",
        "| domain | tried | parsed | solved optimal (n, costs) | solved satisficing | validated (t2r / VAL) "
        "| unsupported feature(s) |",
        "|---|---|---|---|---|---|---|",
    ]
    lines += [domain_row(d) for d in domains]
    dis = [(d["domain"], i["problem"], k, i[k]["validation"]) for d in domains for i in d["instances"]
           for k in ("optimal", "satisficing") if k in i and i[k].get("validation", {}).get("disagreement")]
    own = [(d["domain"], i["problem"], k, i[k]["validation"]) for d in domains for i in d["instances"]
           for k in ("optimal", "satisficing") if k in i and "validation" in i[k]
           and not i[k]["validation"]["t2r"]["valid"]]
    lines += ["", "## t2r / VAL disagreements", ""]
    if not meta["val"]:
        lines.append("VAL not used (no --val).")
    elif dis:
        for dom, p, k, v in dis:
            lines.append(f"- **{dom}/{p}** ({k} plan): {v['disagreement']} — t2r: `{v['t2r']['first_line']}`; "
                         f"VAL: `{v['val']['first_line']}`")
    else:
        lines.append("None.")
    if own:
        lines += ["", "## Plans t2r found but `t2r validate` rejects", ""]
        for dom, p, k, v in own:
            lines.append(f"- **{dom}/{p}** ({k}): `{v['t2r']['first_line']}`")
    lines += ["", "## t2r crashes (exit code other than 0/1/2, or a signal)", ""]
    if crashes:
        for c in crashes:
            lines.append(f"- {c['exit']} in {c['what']}: `{c['cmd']}`")
    else:
        lines.append("None.")
    return "\n".join(lines) + "\n"


# ---------------------------------------------------------------------------------------------------------------


def file_identity(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    mtime = datetime.datetime.fromtimestamp(os.stat(path).st_mtime).astimezone().isoformat(timespec="seconds")
    return {"sha256": h.hexdigest()[:16], "mtime": mtime, "size": os.stat(path).st_size}


def git_commit(path):
    try:
        return subprocess.run(["git", "-C", path, "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                              timeout=10).stdout.strip() or None
    except (OSError, subprocess.SubprocessError):
        return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--benchmarks", required=True, help="checkout of aibasel/downward-benchmarks")
    ap.add_argument("--t2r", required=True, help="the t2r binary")
    ap.add_argument("--instances", type=int, default=3, help="problems per domain (first N by name)")
    ap.add_argument("--time-limit", type=int, default=20, help="seconds per plan run")
    ap.add_argument("--memory-limit", type=int, default=4000, help="MB per plan run")
    ap.add_argument("--val", help="VAL's Validate binary (cross-check of every plan)")
    ap.add_argument("--domains", help="comma-separated domain folders (default: all)")
    ap.add_argument("--out-md", help="Markdown table (default: standard output)")
    ap.add_argument("--out-json", help="raw results as JSON")
    ap.add_argument("--no-snapshot", action="store_true",
                    help="run --t2r itself instead of a copy taken at the start (a rebuild then changes the binary "
                         "in the middle of the run)")
    args = ap.parse_args()

    args.t2r = os.path.abspath(args.t2r)
    if args.val:
        args.val = os.path.abspath(args.val)
        if not os.access(args.val, os.X_OK):
            ap.error(f"--val {args.val} is not an executable")
    bench = os.path.abspath(args.benchmarks)
    if not os.path.isdir(bench):
        ap.error(f"--benchmarks {bench} is not a directory")
    folders = domain_folders(bench)
    if args.domains:
        wanted = [w.strip() for w in args.domains.split(",") if w.strip()]
        names = {n for n, _ in folders}
        missing = [w for w in wanted if w not in names]
        if missing:
            ap.error(f"unknown domain folder(s): {', '.join(missing)}")
        folders = [(n, p) for n, p in folders if n in wanted]

    runner = Runner(args.t2r, args.time_limit, args.memory_limit)
    domains = []
    with tempfile.TemporaryDirectory(prefix="t2r-ipc-coverage-") as tmp:
        ident = runner.snapshot(tmp) if not args.no_snapshot else file_identity(args.t2r)
        vres = runner.run([args.t2r, "--version"], timeout=30)
        version = (vres["stdout"] or vres["stderr"]).strip().split("\n")[0] if vres["rc"] == 0 else \
            f"(no --version: exit {vres['rc']})"
        start = time.monotonic()
        meta = {"command": shlex.join(["python3"] + sys.argv),
                "date": datetime.datetime.now().astimezone().isoformat(timespec="seconds"), "t2r": args.t2r,
                "t2r_version": version, "t2r_binary": ident, "t2r_snapshot": not args.no_snapshot,
                "benchmarks": bench, "benchmarks_commit": git_commit(bench),
                "val": args.val, "instances": args.instances, "time_limit": args.time_limit,
                "memory_limit": args.memory_limit, "hard_timeout": args.time_limit + 30}
        log(f"{version} (sha256 {ident['sha256']}, built {ident['mtime']}); {len(folders)} domain folders; "
            f"limits {args.time_limit} s, {args.memory_limit} MB")
        empty_plan = os.path.join(tmp, "empty.plan")
        open(empty_plan, "w").close()
        for k, (name, folder) in enumerate(folders, 1):
            files = pddl_files(folder)
            problems = [f for f in files if not is_domain_file(f)][:args.instances]
            d = {"domain": name, "folder": folder, "instances": []}
            for prob in problems:
                t0 = time.monotonic()
                inst = run_instance(runner, args, tmp, folder, prob, files, empty_plan)
                d["instances"].append(inst)
                if not inst["parse"]["ok"]:
                    what = "parse failed: " + ", ".join(inst["parse"]["features"])
                else:
                    o = inst["optimal"]
                    what = f"opt {o['status']}" + (f" cost {o['cost']}" if o["status"] == "solved" else "")
                    if "satisficing" in inst:
                        s = inst["satisficing"]
                        what += f", sat {s['status']}" + (f" cost {s['cost']}" if s["status"] == "solved" else "")
                    for kind in ("optimal", "satisficing"):
                        v = inst.get(kind, {}).get("validation")
                        if v:
                            what += f", t2r {'valid' if v['t2r']['valid'] else 'INVALID'}"
                            if "val" in v:
                                what += f", VAL {'valid' if v['val']['valid'] else 'INVALID'}"
                            if v.get("disagreement"):
                                what += f" DISAGREE: {v['disagreement']}"
                log(f"[{k}/{len(folders)}] {name}/{prob}: {what} ({time.monotonic() - t0:.1f} s; "
                    f"{(time.monotonic() - start) / 60:.1f} min total)")
            domains.append(d)
    meta["wall_seconds"] = round(time.monotonic() - start, 1)
    try:
        now = file_identity(args.t2r)
    except OSError:
        now = None
    meta["t2r_binary_changed_during_run"] = now is None or now["sha256"] != ident["sha256"]
    meta["totals"] = totals(domains)
    md = markdown(meta, domains, runner.crashes)
    if args.out_md:
        with open(args.out_md, "w") as f:
            f.write(md)
    else:
        sys.stdout.write(md)
    if args.out_json:
        with open(args.out_json, "w") as f:
            json.dump({"meta": meta, "crashes": runner.crashes, "domains": domains}, f, indent=1)
    t = meta["totals"]
    log(f"done in {meta['wall_seconds'] / 60:.1f} min: {t['domains_parsed_fully']} domains parsed fully, "
        f"{t['domains_parsed_partly']} partly, {t['domains_parsed_not_at_all']} not at all; solved {t['solved']}/"
        f"{t['instances']}; crashes {len(runner.crashes)}; disagreements {t['disagreements']}")


if __name__ == "__main__":
    main()
