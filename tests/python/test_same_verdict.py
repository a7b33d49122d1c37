"""One verdict everywhere: every plan of tests/fixtures that pairs with a domain and a task, every shipped plan and
mutations of the shipped plans (a step dropped, two swapped, the plan truncated) go through the Python module and
through `t2r validate --json`; the documents must be equal (tests/cli/same_verdict_test.cpp pairs them the same way)."""

import pathlib

import pytest

import t2r
from conftest import SOURCE_DIR, cli_json


def plan_lines(text):
    return [l for l in text.splitlines() if l.strip() and not l.strip().startswith(";")]


def task_beside(plan: pathlib.Path, ext: str) -> str:
    return str(plan.parent / (plan.name.split(".")[0] + ext))


def shipped_cases():
    rel = lambda p: p.relative_to(SOURCE_DIR)
    out = [("tests/fixtures/pddl/blocksworld-domain.pddl", "tests/fixtures/pddl/blocksworld-p01.pddl",
            "tests/fixtures/pddl/blocksworld-p01.plan"),
           ("tests/fixtures/validate/wash.t2r", "tests/fixtures/validate/wash.task",
            "tests/fixtures/validate/wash_apple.plan")]
    for p in sorted((SOURCE_DIR / "tests/fixtures/validate").glob("*.plan")):
        if p.name != "wash_apple.plan":
            out.append(("tasks/domains/kitchen.t2r", "tasks/kitchen/wash_lettuce.task", str(rel(p))))
    for folder, domain in (("tasks/kitchen", "kitchen"), ("tasks/alfred20", "kitchen"),
                           ("tasks/realworld", "walkplace")):
        for p in sorted((SOURCE_DIR / folder).glob("*.plan")):
            out.append((f"tasks/domains/{domain}.t2r", task_beside(rel(p), ".task"), str(rel(p))))
    return out


def mutations(steps):
    n, mid = len(steps), len(steps) // 2
    for drop in sorted({0, mid, n - 1}):
        yield f"drop{drop}", steps[:drop] + steps[drop + 1:]
    for i in sorted({0, max(mid - 1, 0)}):
        if i + 1 < n:
            m = list(steps)
            m[i], m[i + 1] = m[i + 1], m[i]
            yield f"swap{i}", m
    yield f"truncate{mid}", steps[:mid]
    yield "truncate0", []


_problems = {}


def problem(domain, task):
    if (domain, task) not in _problems:
        _problems[(domain, task)] = t2r.load(domain, task)
    return _problems[(domain, task)]


def python_answer(domain, task, plan_path, *options):
    kwargs = {"motion": False} if "--no-motion" in options else {}
    try:
        v = t2r.validate(problem(domain, task), pathlib.Path(plan_path), **kwargs)
        return v.exit_code, v.to_dict()
    except t2r.Error as e:
        return e.exit_code, e.to_dict()


def check(domain, task, plan_path):
    # A task with a scene is checked with the motion checks and without, like the command's --no-motion.
    for options in ((), ("--no-motion",)) if "walkplace" in domain else ((),):
        rc, doc = cli_json("validate", domain, task, str(plan_path), *options)
        assert python_answer(domain, task, plan_path, *options) == (rc, doc), (domain, task, plan_path, options)


def test_every_fixture_and_shipped_plan():
    cases = shipped_cases()
    assert len(cases) >= 40
    for c in cases:
        check(*c)


def test_mutations_of_the_shipped_plans(tmp_path):
    mutated = rejected = 0
    for domain, task, plan in shipped_cases():
        if ".bad." in plan or "fixtures" in plan:
            continue
        steps = plan_lines((SOURCE_DIR / plan).read_text())
        if len(steps) < 2:
            continue
        for what, m in mutations(steps):
            path = tmp_path / f"{pathlib.Path(plan).name}.{what}"
            path.write_text("".join(s + "\n" for s in m) if m else "[]\n")
            check(domain, task, path)
            mutated += 1
            v = t2r.validate(problem(domain, task), path, motion=False)
            rejected += 0 if v.valid else 1
    assert mutated >= 100
    assert rejected * 10 >= mutated * 8
