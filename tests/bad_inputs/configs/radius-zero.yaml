# a robot without size
# expect-at: 4:25
# expect: 'radius': expected a positive number (m), found 0
team: [{id: r1, radius: 0}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
