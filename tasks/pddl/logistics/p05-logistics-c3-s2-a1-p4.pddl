(define (problem logistics-c3-s2-a1-p4)
  (:domain logistics)
  (:objects
    city1 city2 city3 - city
    apt1 apt2 apt3 - airport
    loc1-1 loc2-1 loc3-1 - location
    truck1 truck2 truck3 - truck
    plane1 - airplane
    pkg1 pkg2 pkg3 pkg4 - package)
  (:init
    (in-city apt1 city1)
    (in-city loc1-1 city1)
    (at truck1 loc1-1)
    (in-city apt2 city2)
    (in-city loc2-1 city2)
    (at truck2 apt2)
    (in-city apt3 city3)
    (in-city loc3-1 city3)
    (at truck3 apt3)
    (at plane1 apt2)
    (at pkg1 loc1-1)
    (at pkg2 loc3-1)
    (at pkg3 apt1)
    (at pkg4 loc2-1))
  (:goal (and
    (at pkg1 apt3)
    (at pkg2 loc2-1)
    (at pkg3 apt2)
    (at pkg4 apt2))))
