# expect: KD012 2:1
clases:
  Robot: {}
