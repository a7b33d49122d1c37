#!/usr/bin/env python3
"""Generates the gripper family: a robot with two grippers carries n balls from rooma to roomb.

Deterministic (no randomness). With an even number n >= 2 of balls the optimal plan has 3n - 1 steps.
Usage: python3 generate.py [output-dir]   (default: the folder of this script)
"""
import os
import sys

DOMAIN = """(define (domain gripper)
  (:requirements :strips :typing)
  (:types room ball gripper)
  (:predicates (at-robby ?r - room)
               (at ?b - ball ?r - room)
               (free ?g - gripper)
               (carry ?b - ball ?g - gripper))
  (:action move
    :parameters (?from ?to - room)
    :precondition (and (at-robby ?from) (not (= ?from ?to)))
    :effect (and (at-robby ?to) (not (at-robby ?from))))
  (:action pick
    :parameters (?obj - ball ?room - room ?gripper - gripper)
    :precondition (and (at ?obj ?room) (at-robby ?room) (free ?gripper))
    :effect (and (carry ?obj ?gripper) (not (at ?obj ?room)) (not (free ?gripper))))
  (:action drop
    :parameters (?obj - ball ?room - room ?gripper - gripper)
    :precondition (and (carry ?obj ?gripper) (at-robby ?room))
    :effect (and (at ?obj ?room) (free ?gripper) (not (carry ?obj ?gripper)))))
"""

SIZES = [1, 2, 4, 6, 8, 10, 12, 14, 16, 20, 50, 100, 200, 500]


def problem(n):
    balls = " ".join(f"ball{i}" for i in range(1, n + 1))
    init = "\n    ".join(f"(at ball{i} rooma)" for i in range(1, n + 1))
    goal = "\n      ".join(f"(at ball{i} roomb)" for i in range(1, n + 1))
    return f"""(define (problem gripper-n{n})
  (:domain gripper)
  (:objects rooma roomb - room
            left right - gripper
            {balls} - ball)
  (:init (at-robby rooma) (free left) (free right)
    {init})
  (:goal (and
      {goal})))
"""


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(out, "domain.pddl"), "w") as f:
        f.write(DOMAIN)
    for n in SIZES:
        with open(os.path.join(out, f"gripper-n{n:03d}.pddl"), "w") as f:
            f.write(problem(n))


if __name__ == "__main__":
    main()
