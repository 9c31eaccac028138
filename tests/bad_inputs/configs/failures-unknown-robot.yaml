# a failure of a robot not in the team
# expect-at: 8:20
# expect: failure: unknown robot 'r9'; did you mean 'r1'?
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
failures: [{robot: r9, at: 3}]
