# expect: KD012 2:10
classes: [Robot, Part]
