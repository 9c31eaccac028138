# a list for a plugin choice
# expect-at: 8:8
# expect: 'world': expected a plugin id or {id, params}, found a list
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
world: [kinematic]
