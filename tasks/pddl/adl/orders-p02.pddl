; As p01, shipping both orders. Optimal (5): make p1, p2 and p3, ship o1, ship o2.
(define (problem orders-p02)
  (:domain adl-orders)
  (:objects o1 o2 - order p1 p2 p3 - product)
  (:init (includes o1 p1) (includes o1 p2) (includes o2 p2) (includes o2 p3))
  (:goal (forall (?o - order) (shipped ?o))))
