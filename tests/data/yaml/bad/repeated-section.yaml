# expect: KD012 4:1
classes:
  Robot: {}
classes:
  Part: {}
