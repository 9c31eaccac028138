# a word for the agent block
# expect-at: 8:8
# expect: 'agent': expected a mapping, found a scalar
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
agent: fast
