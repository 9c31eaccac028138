# a misspelt world key (kinematic)
mission:
  arena: {size: [3, 3]}
  tasks: [{id: job, type: work, relinfo: {duration: 1, location: [1, 1]}}]
team: [{id: r1}]
world: {id: kinematic, params: {reech: 0.1}}
