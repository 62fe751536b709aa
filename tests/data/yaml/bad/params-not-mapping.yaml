# expect: KD012 4:13
predicates:
  holding:
    params: Robot
