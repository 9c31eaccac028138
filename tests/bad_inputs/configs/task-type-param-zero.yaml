# a task type parameter that must be positive
# expect-at: 8:32
# expect: must be > 0 m
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
task_types: {work: {tolerance: 0}}
