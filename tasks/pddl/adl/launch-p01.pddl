; Packages p1, p2 at the pad, p3 at the depot; the rocket at the pad.
; Optimal (5): load p1 pad, load p2 pad, fly pad depot, load p3 depot, launch.
(define (problem launch-p01)
  (:domain adl-launch)
  (:objects p1 p2 p3 - package pad depot - place)
  (:init (rocket-at pad) (pkg-at p1 pad) (pkg-at p2 pad) (pkg-at p3 depot))
  (:goal (launched)))
