# expect: KD012 8:9
scenarios:
  s1:
    world:
      robot_1:
        class: Robot
        Weight: 1
        Weight: 2
