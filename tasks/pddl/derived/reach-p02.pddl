; A 3x3 grid of rooms, a door between each pair of neighbours; d-a-b joins a and b. The door between r10 and r11 is
; open from the start. Goal: r22 reachable and the open door closed again.
; Optimal (5): at the end d-10-11 is closed, so r22 is reachable along a path that avoids it; every such path has at
; least 4 doors, all closed at the start: 4 opens and the close of d-10-11.
(define (problem reach-p02)
  (:domain derived-reach)
  (:objects r00 r01 r02 r10 r11 r12 r20 r21 r22 - room
            d-00-01 d-01-02 d-10-11 d-11-12 d-20-21 d-21-22
            d-00-10 d-10-20 d-01-11 d-11-21 d-02-12 d-12-22 - door)
  (:init (start r00) (open d-10-11)
         (joins d-00-01 r00 r01) (joins d-00-01 r01 r00) (joins d-01-02 r01 r02) (joins d-01-02 r02 r01)
         (joins d-10-11 r10 r11) (joins d-10-11 r11 r10) (joins d-11-12 r11 r12) (joins d-11-12 r12 r11)
         (joins d-20-21 r20 r21) (joins d-20-21 r21 r20) (joins d-21-22 r21 r22) (joins d-21-22 r22 r21)
         (joins d-00-10 r00 r10) (joins d-00-10 r10 r00) (joins d-10-20 r10 r20) (joins d-10-20 r20 r10)
         (joins d-01-11 r01 r11) (joins d-01-11 r11 r01) (joins d-11-21 r11 r21) (joins d-11-21 r21 r11)
         (joins d-02-12 r02 r12) (joins d-02-12 r12 r02) (joins d-12-22 r12 r22) (joins d-12-22 r22 r12))
  (:goal (and (reachable r22) (not (open d-10-11)))))
