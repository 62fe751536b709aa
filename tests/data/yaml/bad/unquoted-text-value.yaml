# expect: KD012 7:17
scenarios:
  s1:
    world:
      robot_1:
        class: Robot
        Weight: heavy load
