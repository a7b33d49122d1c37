(define (problem clean-n40)
  (:domain kitchen-clean)
  (:objects counter stove sink - place
            knife1 - knife
            pan1 - pan
            carrot1 onion1 pepper1 potato1 tomato1 zucchini1 leek1 garlic1
            carrot2 onion2 pepper2 potato2 tomato2 zucchini2 leek2 garlic2
            carrot3 onion3 pepper3 potato3 tomato3 zucchini3 leek3 garlic3
            carrot4 onion4 pepper4 potato4 tomato4 zucchini4 leek4 garlic4
            carrot5 onion5 pepper5 potato5 tomato5 zucchini5 leek5 garlic5 - ingredient)
  (:init (robot-at counter) (handempty)
    (is-counter counter) (is-stove stove) (is-sink sink)
    (on knife1 counter) (on pan1 stove) (dirty knife1) (dirty pan1)
    (on carrot1 counter) (on onion1 counter) (on pepper1 counter) (on potato1 counter)
    (on tomato1 counter) (on zucchini1 counter) (on leek1 counter) (on garlic1 counter)
    (on carrot2 counter) (on onion2 counter) (on pepper2 counter) (on potato2 counter)
    (on tomato2 counter) (on zucchini2 counter) (on leek2 counter) (on garlic2 counter)
    (on carrot3 counter) (on onion3 counter) (on pepper3 counter) (on potato3 counter)
    (on tomato3 counter) (on zucchini3 counter) (on leek3 counter) (on garlic3 counter)
    (on carrot4 counter) (on onion4 counter) (on pepper4 counter) (on potato4 counter)
    (on tomato4 counter) (on zucchini4 counter) (on leek4 counter) (on garlic4 counter)
    (on carrot5 counter) (on onion5 counter) (on pepper5 counter) (on potato5 counter)
    (on tomato5 counter) (on zucchini5 counter) (on leek5 counter) (on garlic5 counter))
  (:goal (and
      (cooked carrot1) (cooked onion1) (cooked pepper1) (cooked potato1) (cooked tomato1) (cooked zucchini1)
      (cooked leek1) (cooked garlic1) (cooked carrot2) (cooked onion2) (cooked pepper2) (cooked potato2)
      (cooked tomato2) (cooked zucchini2) (cooked leek2) (cooked garlic2) (cooked carrot3) (cooked onion3)
      (cooked pepper3) (cooked potato3) (cooked tomato3) (cooked zucchini3) (cooked leek3) (cooked garlic3)
      (cooked carrot4) (cooked onion4) (cooked pepper4) (cooked potato4) (cooked tomato4) (cooked zucchini4)
      (cooked leek4) (cooked garlic4) (cooked carrot5) (cooked onion5) (cooked pepper5) (cooked potato5)
      (cooked tomato5) (cooked zucchini5) (cooked leek5) (cooked garlic5)
      (not (dirty knife1)) (not (dirty pan1)))))
