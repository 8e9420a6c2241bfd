%YAML 1.2
---
rules: []
---
rules: [1]
...
