# a task of a type no plugin provides
# expect-at: 7:22
# expect: no task_type plugin with id 'wrok'; did you mean 'work'?
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: wrok}
