(define (problem clean-n3)
  (:domain kitchen-clean)
  (:objects counter stove sink - place
            knife1 - knife
            pan1 - pan
            carrot1 onion1 pepper1 - ingredient)
  (:init (robot-at counter) (handempty)
    (is-counter counter) (is-stove stove) (is-sink sink)
    (on knife1 counter) (on pan1 stove) (dirty knife1) (dirty pan1)
    (on carrot1 counter) (on onion1 counter) (on pepper1 counter))
  (:goal (and
      (cooked carrot1) (cooked onion1) (cooked pepper1)
      (not (dirty knife1)) (not (dirty pan1)))))
