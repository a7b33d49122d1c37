; As p01 with a way around the locked door: r1 - r4 - r3. Optimal (2): move r1 r4, move r4 r3.
(define (problem doors-p02)
  (:domain adl-doors)
  (:objects r1 r2 r3 r4 k - room)
  (:init (at r1) (key-at k)
         (link r1 r2) (link r2 r1) (link r2 r3) (link r3 r2) (link r1 k) (link k r1)
         (link r1 r4) (link r4 r1) (link r4 r3) (link r3 r4)
         (locked r2 r3))
  (:goal (at r3)))
