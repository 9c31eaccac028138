# a seed with a fraction
# expect-at: 8:7
# expect: 'seed': expected a non-negative integer, found '1.5'
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
seed: 1.5
