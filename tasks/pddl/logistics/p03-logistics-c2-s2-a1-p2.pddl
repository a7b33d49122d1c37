(define (problem logistics-c2-s2-a1-p2)
  (:domain logistics)
  (:objects
    city1 city2 - city
    apt1 apt2 - airport
    loc1-1 loc2-1 - location
    truck1 truck2 - truck
    plane1 - airplane
    pkg1 pkg2 - package)
  (:init
    (in-city apt1 city1)
    (in-city loc1-1 city1)
    (at truck1 apt1)
    (in-city apt2 city2)
    (in-city loc2-1 city2)
    (at truck2 apt2)
    (at plane1 apt2)
    (at pkg1 apt2)
    (at pkg2 loc2-1))
  (:goal (and
    (at pkg1 loc2-1)
    (at pkg2 apt2))))
