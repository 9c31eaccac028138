# a failure timeout every robot would trip
# expect-at: 8:47
# expect: 'failure_timeout' must exceed 'heartbeat_period'
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
agent: {heartbeat_period: 2, failure_timeout: 1}
