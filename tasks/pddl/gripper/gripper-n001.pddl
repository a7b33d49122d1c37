(define (problem gripper-n1)
  (:domain gripper)
  (:objects rooma roomb - room
            left right - gripper
            ball1 - ball)
  (:init (at-robby rooma) (free left) (free right)
    (at ball1 rooma))
  (:goal (and
      (at ball1 roomb))))
