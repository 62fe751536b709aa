# expect: KD011 5:39
actions:
  move:
    robot commands:
      - MoveTo(to: pose(kit), straight: true)
