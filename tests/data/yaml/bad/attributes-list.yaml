# expect: KD012 4:17
classes:
  Robot:
    attributes: [Weight, Height]
