# expect: KD012 6:32
scenarios:
  s1:
    world:
      a: &loc {class: Point, X: 1}
      b: {class: Thing, Where: *loc}
