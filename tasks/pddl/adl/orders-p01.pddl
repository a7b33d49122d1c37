; o1 includes p1 and p2, o2 includes p2 and p3; ship o1. Optimal (3): make p1, make p2, ship o1.
(define (problem orders-p01)
  (:domain adl-orders)
  (:objects o1 o2 - order p1 p2 p3 - product)
  (:init (includes o1 p1) (includes o1 p2) (includes o2 p2) (includes o2 p3))
  (:goal (shipped o1)))
