#!/usr/bin/env python3
"""Generates the blocksworld family (4 operators, one hand): random initial and goal towers.

Deterministic: instance k uses random.Random(1000 + k). Besides the random instances it writes hand-checked ones whose
optimal lengths are known: the Sussman anomaly (6) and reversing a tower of n blocks (2n for n >= 2: unstack and put
down the top, then move every block once more, the bottom block last with pick-up and stack).
Usage: python3 generate.py [output-dir]   (default: the folder of this script)
"""
import os
import random
import sys

DOMAIN = """(define (domain blocksworld)
  (:requirements :strips :typing :equality)
  (:types block)
  (:predicates (on ?x - block ?y - block)
               (ontable ?x - block)
               (clear ?x - block)
               (handempty)
               (holding ?x - block))
  (:action pick-up
    :parameters (?x - block)
    :precondition (and (clear ?x) (ontable ?x) (handempty))
    :effect (and (holding ?x) (not (ontable ?x)) (not (clear ?x)) (not (handempty))))
  (:action put-down
    :parameters (?x - block)
    :precondition (holding ?x)
    :effect (and (ontable ?x) (clear ?x) (handempty) (not (holding ?x))))
  (:action stack
    :parameters (?x - block ?y - block)
    :precondition (and (holding ?x) (clear ?y) (not (= ?x ?y)))
    :effect (and (on ?x ?y) (clear ?x) (handempty) (not (holding ?x)) (not (clear ?y))))
  (:action unstack
    :parameters (?x - block ?y - block)
    :precondition (and (on ?x ?y) (clear ?x) (handempty) (not (= ?x ?y)))
    :effect (and (holding ?x) (clear ?y) (not (on ?x ?y)) (not (clear ?x)) (not (handempty)))))
"""

RANDOM_SIZES = [3, 4, 5, 6, 7, 8, 9, 10, 12, 14, 16, 20, 30, 40, 60, 100]


def random_towers(blocks, rng):
    order = blocks[:]
    rng.shuffle(order)
    towers = []
    for b in order:
        # Start a new tower with probability 1/3, otherwise put the block on a random existing tower.
        if not towers or rng.random() < 1 / 3:
            towers.append([b])
        else:
            rng.choice(towers).append(b)
    return towers


def atoms(towers, with_state):
    out = []
    for t in towers:
        for i, b in enumerate(t):
            if i == 0:
                if with_state:
                    out.append(f"(ontable {b})")
            else:
                out.append(f"(on {b} {t[i - 1]})")
        if with_state:
            out.append(f"(clear {t[-1]})")
    return out


def problem(name, blocks, init, goal):
    init_atoms = ["(handempty)"] + atoms(init, True)
    goal_atoms = atoms(goal, False)
    return f"""(define (problem {name})
  (:domain blocksworld)
  (:objects {" ".join(blocks)} - block)
  (:init {" ".join(init_atoms)})
  (:goal (and {" ".join(goal_atoms)})))
"""


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(out, "domain.pddl"), "w") as f:
        f.write(DOMAIN)
    with open(os.path.join(out, "sussman.pddl"), "w") as f:
        f.write(problem("sussman", ["a", "b", "c"], [["a", "c"], ["b"]], [["c", "b", "a"]]))
    for n in (3, 4, 5, 8):
        blocks = [f"b{i}" for i in range(1, n + 1)]
        with open(os.path.join(out, f"reverse-{n}.pddl"), "w") as f:
            f.write(problem(f"reverse-{n}", blocks, [blocks], [list(reversed(blocks))]))
    for k, n in enumerate(RANDOM_SIZES, start=1):
        rng = random.Random(1000 + k)
        blocks = [f"b{i}" for i in range(1, n + 1)]
        init = random_towers(blocks, rng)
        goal = random_towers(blocks, rng)
        with open(os.path.join(out, f"random-n{n:03d}.pddl"), "w") as f:
            f.write(problem(f"random-n{n}", blocks, init, goal))


if __name__ == "__main__":
    main()
