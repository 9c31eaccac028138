# a negative step is refused as not positive (0 is refused too)
# expect-at: 8:12
# expect: 'time_step': expected a positive number (s), found -0.1
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
time_step: -0.1
