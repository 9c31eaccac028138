# a negative speed
# expect-at: 4:28
# expect: 'max_speed': expected a positive number (m/s), found -1
team: [{id: r1, max_speed: -1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
