# NaN
# expect-at: 8:12
# expect: 'time_step': expected a finite number (s), found .nan
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
time_step: .nan
