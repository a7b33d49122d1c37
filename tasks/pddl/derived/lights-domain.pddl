; Derived predicates in two strata: a room is lit when a switch wired to it is on, dark when it is not lit (the
; negation of a derived predicate, so `dark` is evaluated after `lit`).
(define (domain derived-lights)
  (:requirements :strips :typing :negative-preconditions :existential-preconditions :universal-preconditions
                 :derived-predicates)
  (:types switch room)
  (:predicates (wired ?s - switch ?r - room) (on ?s - switch) (lit ?r - room) (dark ?r - room))
  (:derived (lit ?r - room) (exists (?s - switch) (and (wired ?s ?r) (on ?s))))
  (:derived (dark ?r - room) (not (lit ?r)))
  (:action switch-on
    :parameters (?s - switch)
    :precondition (not (on ?s))
    :effect (on ?s))
  (:action switch-off
    :parameters (?s - switch)
    :precondition (on ?s)
    :effect (not (on ?s))))
