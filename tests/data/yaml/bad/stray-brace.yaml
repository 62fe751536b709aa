# expect: KD011 2:17
settings: {a: 1}}
