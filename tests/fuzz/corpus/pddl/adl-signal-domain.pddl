; `exists` in a precondition: a place can be signalled while some robot stands there.
(define (domain adl-signal)
  (:requirements :strips :typing :existential-preconditions)
  (:types robot place)
  (:predicates (robot-at ?r - robot ?p - place) (link ?a ?b - place) (signalled ?p - place))
  (:action go
    :parameters (?r - robot ?a ?b - place)
    :precondition (and (robot-at ?r ?a) (link ?a ?b))
    :effect (and (not (robot-at ?r ?a)) (robot-at ?r ?b)))
  (:action signal
    :parameters (?p - place)
    :precondition (exists (?r - robot) (robot-at ?r ?p))
    :effect (signalled ?p)))
