; A goal with `forall`: every package on board, the rocket back at the pad.
; Optimal (5): load p1 pad, load p2 pad, fly pad depot, load p3 depot, fly depot pad.
(define (problem launch-p02)
  (:domain adl-launch)
  (:objects p1 p2 p3 - package pad depot - place)
  (:init (rocket-at pad) (pkg-at p1 pad) (pkg-at p2 pad) (pkg-at p3 depot))
  (:goal (and (forall (?p - package) (in ?p)) (rocket-at pad))))
