# a step longer than the run
# expect-at: 8:12
# expect: 'time_step' must not exceed 'time_limit'
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
time_step: 10
time_limit: 5
