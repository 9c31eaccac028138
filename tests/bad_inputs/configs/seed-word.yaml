# a seed that is not a number
# expect-at: 8:7
# expect: 'seed': expected a non-negative integer, found 'abc'
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
seed: abc
