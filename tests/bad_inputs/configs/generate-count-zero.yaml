# a generator of no robots
# expect-at: 4:26
# expect: 'count': expected 1 to 10000 robots, found 0
team: {generate: {count: 0}}
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
