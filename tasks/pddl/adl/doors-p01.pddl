; r1 - r2 - r3 with the door r2 -> r3 locked; the key is in k, beside r1.
; Optimal (5): move r1 k, take-key k, move k r1, move r1 r2, move r2 r3.
(define (problem doors-p01)
  (:domain adl-doors)
  (:objects r1 r2 r3 k - room)
  (:init (at r1) (key-at k)
         (link r1 r2) (link r2 r1) (link r2 r3) (link r3 r2) (link r1 k) (link k r1)
         (locked r2 r3))
  (:goal (at r3)))
