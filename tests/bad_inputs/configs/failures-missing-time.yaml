# a failure without a time
# expect-at: 8:12
# expect: missing required field 'at': expected a number (s)
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
failures: [{robot: r1}]
