; Conditional effects: moving the briefcase moves everything in it.
(define (domain briefcase)
  (:requirements :strips :typing :conditional-effects :negative-preconditions :action-costs)
  (:types location portable)
  (:constants home - location)
  (:predicates (at-bc ?l - location) (at ?p - portable ?l - location) (in ?p - portable))
  (:functions (total-cost) - number)
  (:action move-bc
    :parameters (?from ?to - location)
    :precondition (and (at-bc ?from) (not (at-bc ?to)))
    :effect (and (at-bc ?to) (not (at-bc ?from))
                 (forall (?p - portable) (when (in ?p) (and (at ?p ?to) (not (at ?p ?from)))))
                 (increase (total-cost) 3)))
  (:action put-in
    :parameters (?p - portable ?l - location)
    :precondition (and (at ?p ?l) (at-bc ?l) (not (in ?p)))
    :effect (and (in ?p) (increase (total-cost) 1)))
  (:action take-out
    :parameters (?p - portable)
    :precondition (in ?p)
    :effect (not (in ?p)))
  (:action leave-home
    :parameters ()
    :precondition (at-bc home)
    :effect (and (when (at-bc home) (not (at-bc home))) (increase (total-cost) 2))))
