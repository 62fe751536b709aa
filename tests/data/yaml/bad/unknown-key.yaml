# expect: KD012 5:5
actions:
  move:
    params: {robot: Robot}
    requirs: [robot-empty(robot)]
