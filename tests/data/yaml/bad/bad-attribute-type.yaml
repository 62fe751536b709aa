# expect: KD002 5:28
classes:
  Robot:
    attributes:
      Weight: ref decimal ?? 
