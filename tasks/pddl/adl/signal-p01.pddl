; A line l1 - l2 - l3 - l4 with robot a at l1 and robot b at l4; signal l3 and l1.
; Optimal (3): signal l1 (a is there), go b l4 l3, signal l3.
(define (problem signal-p01)
  (:domain adl-signal)
  (:objects a b - robot l1 l2 l3 l4 - place)
  (:init (robot-at a l1) (robot-at b l4)
         (link l1 l2) (link l2 l1) (link l2 l3) (link l3 l2) (link l3 l4) (link l4 l3))
  (:goal (and (signalled l3) (signalled l1))))
