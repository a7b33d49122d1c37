(define (problem chill-n001)
  (:domain kitchen)
  ; t2r:directive Chill 1 food(s) in the refrigerator.
  ; t2r:type-predicate is-sliceable sliceable
  ; t2r:type-predicate is-fillable fillable
  ; t2r:type-predicate is-openable openable
  ; t2r:type-predicate is-singleslot singleslot
  ; t2r:type-predicate is-receptacle receptacle
  ; t2r:type-predicate is-container container
  ; t2r:type-predicate is-toggleable toggleable
  ; t2r:type-predicate is-reachable reachable
  ; t2r:type-predicate is-place place
  (:objects
    countertop - countertop
    fridge - fridge
    apple - apple)
  (:init
    (handempty)
    (closed fridge)
    (in apple countertop)
    (is-sliceable apple)
    (is-openable fridge)
    (is-receptacle countertop)
    (is-receptacle fridge)
    (is-reachable countertop)
    (is-reachable fridge)
    (is-place countertop)
    (is-place fridge))
  (:goal (and
    (in apple fridge)
    (cold apple)
    (closed fridge)))
)
