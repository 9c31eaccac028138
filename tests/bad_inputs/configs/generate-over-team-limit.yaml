# two generators that together make a team over the limit of 10000 robots
# expect-at: 6:24
# expect: 'count': 4000 more robots make the team larger than the limit of 10000 robots
team:
  - {generate: {count: 7000, prefix: a}}
  - {generate: {count: 4000, prefix: b}}
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
