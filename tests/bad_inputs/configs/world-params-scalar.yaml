# plugin params that are not a mapping
# expect-at: 8:32
# expect: 'world.params': expected a mapping, found a scalar
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
world: {id: kinematic, params: 3}
