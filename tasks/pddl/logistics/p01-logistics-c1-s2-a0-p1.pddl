(define (problem logistics-c1-s2-a0-p1)
  (:domain logistics)
  (:objects
    city1 - city
    apt1 - airport
    loc1-1 - location
    truck1 - truck
    pkg1 - package)
  (:init
    (in-city apt1 city1)
    (in-city loc1-1 city1)
    (at truck1 apt1)
    (at pkg1 loc1-1))
  (:goal (and
    (at pkg1 apt1))))
