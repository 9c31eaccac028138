# a failure before the start
# expect-at: 8:28
# expect: 'at': expected a non-negative number (s), found -1
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
failures: [{robot: r1, at: -1}]
