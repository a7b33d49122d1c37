; r0 - r1 - r2 - r3 - r4 in a line, and a door from r0 straight to r3. Goal: r4 reachable.
; Optimal (2): open d03 (r0 -> r3), open d34 (r3 -> r4); the line alone takes 4.
(define (problem reach-p01)
  (:domain derived-reach)
  (:objects r0 r1 r2 r3 r4 - room d01 d12 d23 d34 d03 - door)
  (:init (start r0)
         (joins d01 r0 r1) (joins d01 r1 r0) (joins d12 r1 r2) (joins d12 r2 r1)
         (joins d23 r2 r3) (joins d23 r3 r2) (joins d34 r3 r4) (joins d34 r4 r3)
         (joins d03 r0 r3) (joins d03 r3 r0))
  (:goal (reachable r4)))
