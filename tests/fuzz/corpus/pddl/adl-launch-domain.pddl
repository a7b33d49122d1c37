; `forall` in a precondition and in the goal: the rocket leaves once every package is on board.
(define (domain adl-launch)
  (:requirements :strips :typing :universal-preconditions)
  (:types package place)
  (:predicates (pkg-at ?p - package ?l - place) (rocket-at ?l - place) (in ?p - package) (launched))
  (:action load
    :parameters (?p - package ?l - place)
    :precondition (and (pkg-at ?p ?l) (rocket-at ?l))
    :effect (and (in ?p) (not (pkg-at ?p ?l))))
  (:action fly
    :parameters (?a ?b - place)
    :precondition (and (rocket-at ?a) (not (launched)))
    :effect (and (rocket-at ?b) (not (rocket-at ?a))))
  (:action launch
    :parameters ()
    :precondition (forall (?p - package) (in ?p))
    :effect (launched)))
