# a key written twice inside a robot
# expect-at: 4:17
# expect: duplicate key 'id' (first at line 4, column 9)
team: [{id: r1, id: r2}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
