# expect: KD002 5:25
actions:
  move:
    requires:
      - at(robot, here) there
