; Pack the good part, leave the damaged one.
(define (problem skip-damaged)
  (:domain cell-domain)
  (:objects
    arm - Robot
    good bad - Part
    bin1 bin2 - Box
    bench - Table
  )
  (:init
    (cell-ready)
    (robot-empty arm)
    (part-on-table good bench)
    (part-on-table bad bench)
    (part-damaged bad)
    (= (parts-in bin1) 0)
    (= (parts-in bin2) 0)
    (= (capacity bin1) 1)
    (= (capacity bin2) 1.5)
    (= (moves) 0)
  )
  (:goal (and
    (part-in-box good bin2)
    (<= (moves) 10)
  ))
)
