# a misspelt key of a plugin choice
# expect-at: 8:24
# expect: unknown key 'parms'; did you mean 'params'?
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
world: {id: kinematic, parms: {}}
