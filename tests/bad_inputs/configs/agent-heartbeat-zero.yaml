# a zero heartbeat
# expect-at: 8:27
# expect: 'heartbeat_period': expected a positive number (s), found 0
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
agent: {heartbeat_period: 0}
