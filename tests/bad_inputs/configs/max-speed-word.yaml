# a word for a speed
# expect-at: 4:28
# expect: 'max_speed': expected a number (m/s), found 'fast'
team: [{id: r1, max_speed: fast}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
