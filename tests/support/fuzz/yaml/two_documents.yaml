---
medium: {}
---
pair: {}
...
