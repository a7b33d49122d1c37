; s1 lights r1 and r2 and is on; s2 lights r2 and r3; s3 lights r3. Goal: r2 and r3 lit, r1 dark.
; Optimal (2): switch-off s1 (r1 dark, r2 dark), switch-on s2 (r2 and r3 lit).
(define (problem lights-p01)
  (:domain derived-lights)
  (:objects s1 s2 s3 - switch r1 r2 r3 - room)
  (:init (on s1) (wired s1 r1) (wired s1 r2) (wired s2 r2) (wired s2 r3) (wired s3 r3))
  (:goal (and (lit r2) (lit r3) (dark r1))))
