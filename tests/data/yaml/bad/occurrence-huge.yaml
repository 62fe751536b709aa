# expect: KD010 6:21
actions:
  put:
    failures:
      - failure: Part falls
        occurrence: 1e999%
