# task type parameters that are not a mapping
# expect-at: 8:20
# expect: 'task_types.work': expected a mapping of parameters, found a scalar
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
task_types: {work: 3}
