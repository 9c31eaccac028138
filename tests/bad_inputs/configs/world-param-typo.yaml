# a misspelt parameter of the world plugin
# expect-at: 8:33
# expect: unknown key 'reech'; did you mean 'reach'?
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
world: {id: kinematic, params: {reech: 0.1}}
