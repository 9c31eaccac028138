# a list for an id
# expect-at: 4:13
# expect: 'id': expected a string, found a list
team: [{id: [r1]}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
