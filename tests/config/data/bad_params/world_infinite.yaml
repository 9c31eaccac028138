# an infinite world parameter (box2d)
mission:
  arena: {size: [3, 3]}
  tasks: [{id: job, type: work, relinfo: {duration: 1, location: [1, 1]}}]
team: [{id: r1}]
world: {id: box2d, params: {contact_friction: .inf}}
