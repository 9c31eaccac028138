# the same robot twice
# expect-at: 6:5
# expect: duplicate robot id 'r1' (first declared at 
team:
  - {id: r1}
  - {id: r1}
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
