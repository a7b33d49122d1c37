(define (problem logistics-c2-s3-a1-p3)
  (:domain logistics)
  (:objects
    city1 city2 - city
    apt1 apt2 - airport
    loc1-1 loc1-2 loc2-1 loc2-2 - location
    truck1 truck2 - truck
    plane1 - airplane
    pkg1 pkg2 pkg3 - package)
  (:init
    (in-city apt1 city1)
    (in-city loc1-1 city1)
    (in-city loc1-2 city1)
    (at truck1 loc1-2)
    (in-city apt2 city2)
    (in-city loc2-1 city2)
    (in-city loc2-2 city2)
    (at truck2 apt2)
    (at plane1 apt1)
    (at pkg1 loc1-2)
    (at pkg2 loc2-2)
    (at pkg3 loc2-1))
  (:goal (and
    (at pkg1 apt1)
    (at pkg2 loc2-1)
    (at pkg3 loc2-2))))
