# expect: KD003 5:18
actions:
  move:
    requires:
      - at(robot,
