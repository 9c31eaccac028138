# a misspelt agent key
# expect-at: 8:9
# expect: unknown key 'heartbeat_perod'; did you mean 'heartbeat_period'?
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
agent: {heartbeat_perod: 1}
