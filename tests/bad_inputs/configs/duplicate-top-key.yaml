# a key written twice (yaml-cpp would keep the first)
# expect-at: 9:1
# expect: duplicate key 'seed' (first at line 8, column 1)
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
seed: 1
seed: 2
