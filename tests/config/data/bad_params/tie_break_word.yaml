# a tie-break tolerance given as a word (gpr)
mission:
  arena: {size: [3, 3]}
  tasks: [{id: job, type: work, relinfo: {duration: 1, location: [1, 1]}}]
team: [{id: r1}]
world: kinematic
tie_break: {id: gpr, params: {cost_epsilon: tiny}}
