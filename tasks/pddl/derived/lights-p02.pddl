; The same house with s1 and s2 on. Goal: every room dark but r3, which is lit.
; Optimal (3): r1 and r2 dark need s1 and s2 off (2); r3 lit then needs s3 on (1).
(define (problem lights-p02)
  (:domain derived-lights)
  (:objects s1 s2 s3 - switch r1 r2 r3 - room)
  (:init (on s1) (on s2) (wired s1 r1) (wired s1 r2) (wired s2 r2) (wired s2 r3) (wired s3 r3))
  (:goal (and (lit r3) (forall (?r - room) (or (dark ?r) (= ?r r3))))))
