# a relinfo key the task type does not know
# expect-at: 7:38
# expect: unknown key 'duraton'; did you mean 'duration'?
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duraton: 1}}
