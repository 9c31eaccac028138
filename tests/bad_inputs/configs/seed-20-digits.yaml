# a seed past 2^64 - 1
# expect-at: 8:7
# expect: 'seed': expected a non-negative integer, found '99999999999999999999'
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
seed: 99999999999999999999
