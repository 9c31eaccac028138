# a step so short that the run would never end (1e303 steps)
# expect-at: 8:12
# expect: 'time_step' 1e-300 s makes 1e+303 steps up to time_limit 1000 s; at most 100000000 steps are allowed
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
time_step: 1e-300
time_limit: 1000
