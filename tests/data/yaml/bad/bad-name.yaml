# expect: KD012 3:3
classes:
  Robot arm: {}
