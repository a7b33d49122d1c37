; `either` parameter types: a refuel action for trucks and airplanes.
(define (domain logistics-either)
  (:requirements :strips :typing)
  (:types truck airplane - vehicle package - object place)
  (:predicates (at ?v - (either truck airplane package) ?p - place) (fuelled ?v - vehicle))
  (:action refuel
    :parameters (?v - (either truck airplane) ?p - place)
    :precondition (at ?v ?p)
    :effect (fuelled ?v)))
