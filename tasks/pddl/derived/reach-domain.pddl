; Derived predicates with recursion: a room is reachable from the start through open doors (a transitive closure,
; one stratum that reads its own heads); opening a door needs one of its rooms reachable.
(define (domain derived-reach)
  (:requirements :strips :typing :negative-preconditions :existential-preconditions :derived-predicates)
  (:types room door)
  (:predicates (start ?r - room) (joins ?d - door ?a ?b - room) (open ?d - door) (reachable ?r - room))
  (:derived (reachable ?r - room) (start ?r))
  (:derived (reachable ?r - room)
    (exists (?d - door ?q - room) (and (reachable ?q) (joins ?d ?q ?r) (open ?d))))
  (:action open
    :parameters (?d - door ?a ?b - room)
    :precondition (and (joins ?d ?a ?b) (reachable ?a) (not (open ?d)))
    :effect (open ?d))
  (:action close
    :parameters (?d - door)
    :precondition (open ?d)
    :effect (not (open ?d))))
