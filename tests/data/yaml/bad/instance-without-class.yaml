# expect: KD012 5:7
scenarios:
  s1:
    world:
      robot_1:
        Weight: 1
