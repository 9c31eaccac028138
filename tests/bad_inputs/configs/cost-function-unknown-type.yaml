# a cost function for a type no task has
# expect-at: 8:18
# expect: 'cost_functions': no task of the mission has type 'wrk'; did you mean 'work'?
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
cost_functions: {wrk: travel-time}
