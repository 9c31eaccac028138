# a list as a mapping key
# expect-at: 8:3
# expect: a mapping key must be a plain name, not a list, mapping, alias or null
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
? [a, b]
: 1
