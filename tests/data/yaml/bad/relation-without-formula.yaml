# expect: KD012 3:3
relations:
  Touching:
    params: [a, b]
