(define (problem logistics-c3-s3-a1-p5)
  (:domain logistics)
  (:objects
    city1 city2 city3 - city
    apt1 apt2 apt3 - airport
    loc1-1 loc1-2 loc2-1 loc2-2 loc3-1 loc3-2 - location
    truck1 truck2 truck3 - truck
    plane1 - airplane
    pkg1 pkg2 pkg3 pkg4 pkg5 - package)
  (:init
    (in-city apt1 city1)
    (in-city loc1-1 city1)
    (in-city loc1-2 city1)
    (at truck1 loc1-2)
    (in-city apt2 city2)
    (in-city loc2-1 city2)
    (in-city loc2-2 city2)
    (at truck2 loc2-1)
    (in-city apt3 city3)
    (in-city loc3-1 city3)
    (in-city loc3-2 city3)
    (at truck3 apt3)
    (at plane1 apt3)
    (at pkg1 apt1)
    (at pkg2 loc3-2)
    (at pkg3 apt2)
    (at pkg4 loc3-1)
    (at pkg5 apt2))
  (:goal (and
    (at pkg1 apt3)
    (at pkg2 loc1-1)
    (at pkg3 loc2-1)
    (at pkg4 loc2-1)
    (at pkg5 loc2-1))))
