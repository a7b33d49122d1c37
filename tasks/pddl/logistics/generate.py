#!/usr/bin/env python3
"""Generates a logistics-like family: trucks move packages inside cities, airplanes between the cities' airports.

Deterministic: instance k uses random.Random(2000 + k) for the package origins and destinations.
Usage: python3 generate.py [output-dir]   (default: the folder of this script)
"""
import os
import random
import sys

DOMAIN = """(define (domain logistics)
  (:requirements :strips :typing)
  (:types truck airplane - vehicle
          package vehicle - physobj
          airport location - place
          city place physobj - object)
  (:predicates (in-city ?loc - place ?city - city)
               (at ?obj - physobj ?loc - place)
               (in ?pkg - package ?veh - vehicle))
  (:action load-truck
    :parameters (?pkg - package ?truck - truck ?loc - place)
    :precondition (and (at ?truck ?loc) (at ?pkg ?loc))
    :effect (and (not (at ?pkg ?loc)) (in ?pkg ?truck)))
  (:action load-airplane
    :parameters (?pkg - package ?airplane - airplane ?loc - place)
    :precondition (and (at ?pkg ?loc) (at ?airplane ?loc))
    :effect (and (not (at ?pkg ?loc)) (in ?pkg ?airplane)))
  (:action unload-truck
    :parameters (?pkg - package ?truck - truck ?loc - place)
    :precondition (and (at ?truck ?loc) (in ?pkg ?truck))
    :effect (and (not (in ?pkg ?truck)) (at ?pkg ?loc)))
  (:action unload-airplane
    :parameters (?pkg - package ?airplane - airplane ?loc - place)
    :precondition (and (in ?pkg ?airplane) (at ?airplane ?loc))
    :effect (and (not (in ?pkg ?airplane)) (at ?pkg ?loc)))
  (:action drive-truck
    :parameters (?truck - truck ?loc-from - place ?loc-to - place ?city - city)
    :precondition (and (at ?truck ?loc-from) (in-city ?loc-from ?city) (in-city ?loc-to ?city)
                       (not (= ?loc-from ?loc-to)))
    :effect (and (not (at ?truck ?loc-from)) (at ?truck ?loc-to)))
  (:action fly-airplane
    :parameters (?airplane - airplane ?loc-from - airport ?loc-to - airport)
    :precondition (and (at ?airplane ?loc-from) (not (= ?loc-from ?loc-to)))
    :effect (and (not (at ?airplane ?loc-from)) (at ?airplane ?loc-to))))
"""

# (cities, places per city including the airport, airplanes, packages)
SIZES = [(1, 2, 0, 1), (2, 2, 1, 1), (2, 2, 1, 2), (2, 3, 1, 3), (3, 2, 1, 4), (3, 3, 1, 5), (4, 3, 2, 6),
         (5, 3, 2, 10), (8, 4, 3, 30), (12, 5, 4, 80), (20, 5, 6, 200)]


def problem(k, cities, places, planes, packages):
    rng = random.Random(2000 + k)
    city_names = [f"city{c}" for c in range(1, cities + 1)]
    airports = [f"apt{c}" for c in range(1, cities + 1)]
    locations = [[f"loc{c}-{p}" for p in range(1, places)] for c in range(1, cities + 1)]
    all_places = [[airports[c]] + locations[c] for c in range(cities)]
    trucks = [f"truck{c}" for c in range(1, cities + 1)]
    airplanes = [f"plane{a}" for a in range(1, planes + 1)]
    pkgs = [f"pkg{p}" for p in range(1, packages + 1)]
    init = []
    for c in range(cities):
        for pl in all_places[c]:
            init.append(f"(in-city {pl} {city_names[c]})")
        init.append(f"(at {trucks[c]} {rng.choice(all_places[c])})")
    for a in airplanes:
        init.append(f"(at {a} {rng.choice(airports)})")
    goal = []
    flat = [pl for ps in all_places for pl in ps]
    for p in pkgs:
        src = rng.choice(flat)
        dst = rng.choice([x for x in flat if x != src])
        # Without airplanes every package stays in its city.
        if not airplanes:
            city = next(i for i, ps in enumerate(all_places) if src in ps)
            dst = rng.choice([x for x in all_places[city] if x != src])
        init.append(f"(at {p} {src})")
        goal.append(f"(at {p} {dst})")
    objects = [
        f"{' '.join(city_names)} - city",
        f"{' '.join(airports)} - airport",
    ]
    locs = [l for ls in locations for l in ls]
    if locs:
        objects.append(f"{' '.join(locs)} - location")
    objects.append(f"{' '.join(trucks)} - truck")
    if airplanes:
        objects.append(f"{' '.join(airplanes)} - airplane")
    objects.append(f"{' '.join(pkgs)} - package")
    name = f"logistics-c{cities}-s{places}-a{planes}-p{packages}"
    nl = "\n    "
    return name, f"""(define (problem {name})
  (:domain logistics)
  (:objects
    {nl.join(objects)})
  (:init
    {nl.join(init)})
  (:goal (and
    {nl.join(goal)})))
"""


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(out, "domain.pddl"), "w") as f:
        f.write(DOMAIN)
    for k, size in enumerate(SIZES, start=1):
        name, text = problem(k, *size)
        with open(os.path.join(out, f"p{k:02d}-{name}.pddl"), "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
