# a robot without an id
# expect-at: 4:8
# expect: missing required field 'id': expected a string
team: [{capabilities: [a]}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
