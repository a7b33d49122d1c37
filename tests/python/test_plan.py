"""t2r.plan: A*/LM-cut and greedy search with limits, its document equal to `t2r plan --json`'s (timings aside), and
the GIL released while it searches."""

import threading
import time

import pytest

import t2r
from conftest import KITCHEN, cli_json

GRIPPER = ("tasks/pddl/gripper/domain.pddl", "tasks/pddl/gripper/gripper-n020.pddl")


def without_timings(doc):
    doc = dict(doc)
    doc.pop("total_seconds", None)
    if doc.get("statistics"):
        doc["statistics"] = {k: v for k, v in doc["statistics"].items()
                             if k not in ("search_seconds", "peak_memory_kb", "state_memory_bytes")}
    if doc.get("motion"):
        doc["motion"] = {k: v for k, v in doc["motion"].items() if k != "planning_ms"}
    return doc


def test_astar_lmcut_is_optimal_and_matches_the_cli(wash):
    r = t2r.plan(wash)
    assert r and r.solved and r.optimal and r.cost == 11 and len(r.plan) == 11
    assert r.to_dict()["search"] == "astar" and r.to_dict()["heuristic"] == "lmcut"
    rc, doc = cli_json("plan", KITCHEN, "tasks/kitchen/wash_lettuce.task")
    assert (r.exit_code, without_timings(r.to_dict())) == (rc, without_timings(doc))
    assert t2r.validate(wash, r).valid


def test_greedy_search_with_a_heuristic_list():
    p = t2r.load(*GRIPPER)
    r = t2r.plan(p, search="gbfs", heuristic=["ff", "lmcount"])
    assert r.solved and not r.optimal
    rc, doc = cli_json("plan", *GRIPPER, "--search", "gbfs", "--heuristic", "ff,lmcount")
    assert without_timings(r.to_dict()) == without_timings(doc)


def test_node_limit():
    p = t2r.load(GRIPPER[0], "tasks/pddl/gripper/gripper-n012.pddl")
    r = t2r.plan(p, heuristic="blind", node_limit=50)
    assert not r and r.status == "node-limit" and r.exit_code == 1
    assert r.message == "no plan found within the node limit of 50 expansions"


def test_the_time_limit_interrupts_the_search():
    p = t2r.load(*GRIPPER)
    t0 = time.monotonic()
    r = t2r.plan(p, heuristic="blind", symmetry=False, stubborn_sets=False, time_limit=0.5)
    assert time.monotonic() - t0 < 10
    assert r.status == "time-limit" and r.exit_code == 1 and r.plan == []
    assert r.message == "no plan found within the time limit of 0.5s"


def slow_grounding():
    """A task whose grounding takes minutes (tests/support/t2r_test/pddl_helpers.hpp, slow_grounding_pddl)."""
    domain = ("(define (domain slow) (:predicates (edge ?x ?y) (r ?x))\n"
              "  (:action a :parameters (?a ?b ?c ?d ?e ?f ?g)\n"
              "   :precondition (and (edge ?a ?b) (edge ?b ?c) (edge ?c ?d) (edge ?d ?e) (edge ?e ?f) (edge ?f ?g)"
              " (edge ?g ?a))\n"
              "   :effect (r ?a)))\n")
    objects = "".join(f" l{i} r{i}" for i in range(20))
    init = "".join(f" (edge l{i} r{j}) (edge r{j} l{i})" for i in range(20) for j in range(20))
    problem = f"(define (problem sp) (:domain slow) (:objects{objects})\n (:init{init})\n (:goal (r l0)))\n"
    return t2r.loads(domain, problem, domain_name="slow-d.pddl", problem_name="slow-p.pddl")


def test_the_time_limit_holds_while_grounding_too():
    r = t2r.plan(slow_grounding(), time_limit=0.3)
    assert r.status == "time-limit"
    assert r.message == "no plan found within the time limit of 0.3s"
    assert [d.code for d in r.diagnostics] == ["E502"]


def test_the_gil_is_released_while_planning():
    p = slow_grounding()
    ticks = []
    done = threading.Event()

    def tick():
        while not done.is_set():
            ticks.append(1)
            time.sleep(0.01)

    t = threading.Thread(target=tick)
    t.start()
    try:
        t2r.plan(p, time_limit=1.0)
    finally:
        done.set()
        t.join()
    assert len(ticks) >= 20  # the other thread ran during the one-second search


def test_bad_options_raise_the_cli_usage_errors(wash):
    with pytest.raises(t2r.Error) as e:
        t2r.plan(wash, search="astra")
    assert e.value.code == "usage" and "astar" in e.value.message
    rc, doc = cli_json("plan", KITCHEN, "tasks/kitchen/wash_lettuce.task", "--search", "astra")
    assert e.value.to_dict() == doc
    with pytest.raises(t2r.Error):
        t2r.plan(wash, heuristic=["ff", "lmcount"])  # several heuristics need gbfs
    with pytest.raises(t2r.Error):
        t2r.plan(wash, time_limit=-1)


def test_plan_from_a_prefix(wash):
    full = t2r.plan(wash)
    rest = t2r.plan(wash, prefix=full.plan[:4])
    assert rest.cost == 7
    assert t2r.validate(wash, rest, prefix=full.plan[:4]).valid


def test_one_problem_answers_several_threads_at_once(wash):
    results = [None] * 4

    def run(i):
        results[i] = t2r.plan(wash, search="gbfs" if i % 2 else "astar").plan

    threads = [threading.Thread(target=run, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results[0] == results[2] and results[1] == results[3] and all(results)
