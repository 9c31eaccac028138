# a failure that would never happen
# expect-at: 8:28
# expect: 'at': 7200 s is past the time limit (3600 s)
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
failures: [{robot: r1, at: 7200}]
