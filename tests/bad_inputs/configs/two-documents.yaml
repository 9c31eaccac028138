# two YAML documents in one file
# expect-at: 8:1
# expect: more than one YAML document ('---'); expected exactly one
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
---
team: [{id: r1}]
