# expect: KD012 4:15
classes:
  Robot:
    abstract: yes
