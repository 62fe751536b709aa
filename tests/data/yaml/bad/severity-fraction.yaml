# expect: KD010 7:42
actions:
  put:
    failures:
      - failure: Part falls
        effects:
          - {effect: Downtime, severity: 9.5}
