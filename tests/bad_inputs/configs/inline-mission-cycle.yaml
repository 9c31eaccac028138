# a dependency cycle in an inline mission
# expect-at: 8:7
# expect: dependency cycle: b -> a -> b
team: [{id: r1}]
mission:
  tasks:
    - {id: a, type: work, deps: [b], relinfo: {duration: 1}}
    - {id: b, type: work, deps: [a], relinfo: {duration: 1}}
