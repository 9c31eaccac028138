# a word for a flag the agents read
# expect-at: 8:25
# expect: 'defer_announce': expected true or false, found 'often'
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
agent: {defer_announce: often}
