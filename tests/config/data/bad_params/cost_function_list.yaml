# a cost-function parameter given as a list (travel-time)
mission:
  arena: {size: [3, 3]}
  tasks: [{id: job, type: work, relinfo: {duration: 1, location: [1, 1]}}]
team: [{id: r1}]
world: kinematic
cost_functions:
  work: {id: travel-time, params: {duration_weight: [1, 2]}}
