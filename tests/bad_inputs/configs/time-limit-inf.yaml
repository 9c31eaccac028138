# infinity
# expect-at: 8:13
# expect: 'time_limit': expected a finite number (s), found .inf
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
time_limit: .inf
