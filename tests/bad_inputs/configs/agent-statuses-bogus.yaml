# a traffic rule the agents do not know (read by the loader, not by the agent)
# expect-at: 8:19
# expect: 'statuses': expected 'delta' or 'periodic', found 'bogus'
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
agent: {statuses: bogus}
