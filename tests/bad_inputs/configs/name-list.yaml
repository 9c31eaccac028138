# a list for the name
# expect-at: 8:7
# expect: 'name': expected a string, found a list
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
name: [a]
