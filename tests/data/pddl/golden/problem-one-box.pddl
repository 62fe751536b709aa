; Pack two parts into one box.
(define (problem one-box)
  (:domain cell-domain)
  (:objects
    arm - Robot
    p1 p2 - Part
    bin - Box
    bench - Table
  )
  (:init
    (cell-ready)
    (robot-empty arm)
    (part-on-table p1 bench)
    (part-on-table p2 bench)
    (= (parts-in bin) 0)
    (= (capacity bin) 2)
    (= (moves) 0)
  )
  (:goal (and
    (part-in-box p1 bin)
    (part-in-box p2 bin)
    (= (parts-in bin) (capacity bin))
  ))
)
