# expect: KD011 3:1
classes: {}
---
classes: {}
