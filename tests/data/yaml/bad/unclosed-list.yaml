# expect: KD011 3:21
enums:
  Unit: [meter, inch
