# expect: KD002 5:14
predicates:
  holding:
    holds when: Touching(a, b)
      and or Near(a, b)
