(define (problem clean-n10)
  (:domain kitchen-clean)
  (:objects counter stove sink - place
            knife1 - knife
            pan1 - pan
            carrot1 onion1 pepper1 potato1 tomato1 zucchini1 leek1 garlic1
            carrot2 onion2 - ingredient)
  (:init (robot-at counter) (handempty)
    (is-counter counter) (is-stove stove) (is-sink sink)
    (on knife1 counter) (on pan1 stove) (dirty knife1) (dirty pan1)
    (on carrot1 counter) (on onion1 counter) (on pepper1 counter) (on potato1 counter)
    (on tomato1 counter) (on zucchini1 counter) (on leek1 counter) (on garlic1 counter)
    (on carrot2 counter) (on onion2 counter))
  (:goal (and
      (cooked carrot1) (cooked onion1) (cooked pepper1) (cooked potato1) (cooked tomato1) (cooked zucchini1)
      (cooked leek1) (cooked garlic1) (cooked carrot2) (cooked onion2)
      (not (dirty knife1)) (not (dirty pan1)))))
