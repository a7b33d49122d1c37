; `or` in a precondition: a locked door opens for whoever holds the key.
(define (domain adl-doors)
  (:requirements :strips :typing :negative-preconditions :disjunctive-preconditions)
  (:types room)
  (:predicates (at ?r - room) (link ?a ?b - room) (locked ?a ?b - room) (key-at ?r - room) (has-key))
  (:action move
    :parameters (?a ?b - room)
    :precondition (and (at ?a) (link ?a ?b) (or (not (locked ?a ?b)) (has-key)))
    :effect (and (not (at ?a)) (at ?b)))
  (:action take-key
    :parameters (?r - room)
    :precondition (and (at ?r) (key-at ?r))
    :effect (and (has-key) (not (key-at ?r)))))
