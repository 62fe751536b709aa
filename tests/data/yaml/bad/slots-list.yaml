# expect: KD012 7:16
scenarios:
  s1:
    world:
      robot_1:
        class: Robot
        slots: [Weight, Height]
