(define (domain kitchen-clean)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types place item - object
          tool ingredient - item
          knife pan - tool)
  (:predicates (robot-at ?p - place)
               (handempty)
               (holding ?x - item)
               (on ?x - item ?p - place)
               (is-counter ?p - place)
               (is-stove ?p - place)
               (is-sink ?p - place)
               (dirty ?t - tool)
               (chopped ?i - ingredient)
               (cooked ?i - ingredient))
  (:action move
    :parameters (?from ?to - place)
    :precondition (and (robot-at ?from) (not (= ?from ?to)))
    :effect (and (robot-at ?to) (not (robot-at ?from))))
  (:action pick
    :parameters (?x - item ?p - place)
    :precondition (and (robot-at ?p) (on ?x ?p) (handempty))
    :effect (and (holding ?x) (not (on ?x ?p)) (not (handempty))))
  (:action put
    :parameters (?x - item ?p - place)
    :precondition (and (robot-at ?p) (holding ?x))
    :effect (and (on ?x ?p) (handempty) (not (holding ?x))))
  (:action chop
    :parameters (?i - ingredient ?k - knife ?p - place)
    :precondition (and (is-counter ?p) (robot-at ?p) (on ?i ?p) (holding ?k) (not (dirty ?k)))
    :effect (and (chopped ?i) (dirty ?k)))
  (:action cook
    :parameters (?i - ingredient ?n - pan ?p - place)
    :precondition (and (is-stove ?p) (robot-at ?p) (on ?n ?p) (holding ?i) (chopped ?i) (not (dirty ?n)))
    :effect (and (cooked ?i) (on ?i ?p) (handempty) (not (holding ?i)) (dirty ?n)))
  (:action wash
    :parameters (?t - tool ?p - place)
    :precondition (and (is-sink ?p) (robot-at ?p) (holding ?t) (dirty ?t))
    :effect (and (not (dirty ?t)))))
