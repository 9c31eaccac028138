# an agent key nobody reads
# expect-at: 8:9
# expect: unknown key 'gossip'; expected one of:
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
agent: {gossip: 2}
