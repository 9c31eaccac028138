# a negative task-type parameter (work)
mission:
  arena: {size: [3, 3]}
  tasks: [{id: job, type: work, relinfo: {duration: 1, location: [1, 1]}}]
team: [{id: r1}]
world: kinematic
task_types:
  work: {tolerance: -3}
