# a name for a team
# expect-at: 4:7
# expect: 'team': expected a list of robots or {generate: {...}}, found a scalar
team: r1
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
