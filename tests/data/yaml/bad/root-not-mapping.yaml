# expect: KD012 2:1
- classes
- actions
