# expect: KD012 6:21
actions:
  put:
    failures:
      - failure: Part falls
        occurrence: often
