# Several documents: only the first is read.
%YAML 1.2
---
channels: []
...
---
hal: {backend: sim}
