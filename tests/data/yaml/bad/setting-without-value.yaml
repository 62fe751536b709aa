# expect: KD012 3:9
settings:
  speed:
