; `imply` under `forall` in a precondition (the shape of openstacks): an order ships once every product it includes
; is made.
(define (domain adl-orders)
  (:requirements :strips :typing :adl)
  (:types order product)
  (:predicates (includes ?o - order ?p - product) (made ?p - product) (shipped ?o - order))
  (:action make
    :parameters (?p - product)
    :precondition (not (made ?p))
    :effect (made ?p))
  (:action ship
    :parameters (?o - order)
    :precondition (and (not (shipped ?o)) (forall (?p - product) (imply (includes ?o ?p) (made ?p))))
    :effect (shipped ?o)))
