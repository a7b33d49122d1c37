#!/usr/bin/env python3
"""Generates the kitchen_clean family: a one-handed robot chops and cooks n ingredients with one knife and one pan,
and each use dirties the tool.

A STRIPS kitchen with negative preconditions (the point of the family): chopping needs a knife that is
`(not (dirty ?k))` and dirties it, cooking needs a pan on the stove that is not dirty and dirties it, and washing a
held tool at the sink cleans it. The robot moves between the counter, the stove and the sink and picks up and puts
down one thing at a time. The goal: every ingredient cooked and both tools clean again `(not (dirty ...))`, a
negative goal. With one knife and one pan every plan washes the knife between two chops and the pan between two
cooks; a relaxation that drops negative preconditions sees none of those washes.

  * domain.pddl        the domain above
  * clean-nNNN.pddl    n = 3, 4, 6, 10, 20, 40 ingredients on the counter, the knife on the counter and the pan on
                       the stove, both left dirty, the robot at the counter with its hand empty

The tools start dirty so that even the start state needs washes a relaxation can see: the delete relaxation never
makes an atom false again, so from a state where a tool is clean it counts no wash of that tool at all, and from any
state at most one.

Deterministic (no randomness). Usage: python3 generate.py [output-dir]   (default: the folder of this script)
"""
import os
import sys

DOMAIN = """(define (domain kitchen-clean)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types place item - object
          tool ingredient - item
          knife pan - tool)
  (:predicates (robot-at ?p - place)
               (handempty)
               (holding ?x - item)
               (on ?x - item ?p - place)
               (is-counter ?p - place)
               (is-stove ?p - place)
               (is-sink ?p - place)
               (dirty ?t - tool)
               (chopped ?i - ingredient)
               (cooked ?i - ingredient))
  (:action move
    :parameters (?from ?to - place)
    :precondition (and (robot-at ?from) (not (= ?from ?to)))
    :effect (and (robot-at ?to) (not (robot-at ?from))))
  (:action pick
    :parameters (?x - item ?p - place)
    :precondition (and (robot-at ?p) (on ?x ?p) (handempty))
    :effect (and (holding ?x) (not (on ?x ?p)) (not (handempty))))
  (:action put
    :parameters (?x - item ?p - place)
    :precondition (and (robot-at ?p) (holding ?x))
    :effect (and (on ?x ?p) (handempty) (not (holding ?x))))
  (:action chop
    :parameters (?i - ingredient ?k - knife ?p - place)
    :precondition (and (is-counter ?p) (robot-at ?p) (on ?i ?p) (holding ?k) (not (dirty ?k)))
    :effect (and (chopped ?i) (dirty ?k)))
  (:action cook
    :parameters (?i - ingredient ?n - pan ?p - place)
    :precondition (and (is-stove ?p) (robot-at ?p) (on ?n ?p) (holding ?i) (chopped ?i) (not (dirty ?n)))
    :effect (and (cooked ?i) (on ?i ?p) (handempty) (not (holding ?i)) (dirty ?n)))
  (:action wash
    :parameters (?t - tool ?p - place)
    :precondition (and (is-sink ?p) (robot-at ?p) (holding ?t) (dirty ?t))
    :effect (and (not (dirty ?t)))))
"""

SIZES = [3, 4, 6, 10, 20, 40]
KINDS = ["carrot", "onion", "pepper", "potato", "tomato", "zucchini", "leek", "garlic"]


def ingredients(n):
    return [f"{KINDS[i % len(KINDS)]}{i // len(KINDS) + 1}" for i in range(n)]


def lines(items, per_line):
    return [" ".join(items[k:k + per_line]) for k in range(0, len(items), per_line)]


def problem(n):
    names = ingredients(n)
    objects = "\n            ".join(lines(names, 8))
    init = "\n    ".join(lines([f"(on {x} counter)" for x in names], 4))
    goal = "\n      ".join(lines([f"(cooked {x})" for x in names], 6))
    return f"""(define (problem clean-n{n})
  (:domain kitchen-clean)
  (:objects counter stove sink - place
            knife1 - knife
            pan1 - pan
            {objects} - ingredient)
  (:init (robot-at counter) (handempty)
    (is-counter counter) (is-stove stove) (is-sink sink)
    (on knife1 counter) (on pan1 stove) (dirty knife1) (dirty pan1)
    {init})
  (:goal (and
      {goal}
      (not (dirty knife1)) (not (dirty pan1)))))
"""


def write(path, text):
    with open(path, "w", newline="\n") as f:
        f.write(text)


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    os.makedirs(out, exist_ok=True)
    write(os.path.join(out, "domain.pddl"), DOMAIN)
    for n in SIZES:
        write(os.path.join(out, f"clean-n{n:03d}.pddl"), problem(n))


if __name__ == "__main__":
    main()
