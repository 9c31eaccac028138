# a unit in the number
# expect-at: 8:13
# expect: 'time_limit': expected a number (s), found '1h'
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
time_limit: 1h
