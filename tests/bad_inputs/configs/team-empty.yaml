# an empty team
# expect-at: 4:7
# expect: 'team': expected at least one robot
team: []
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
