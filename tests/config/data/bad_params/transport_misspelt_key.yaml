# a misspelt key (zmq_radio): refused with the nearest
mission:
  arena: {size: [3, 3]}
  tasks: [{id: job, type: work, relinfo: {duration: 1, location: [1, 1]}}]
team: [{id: r1}]
world: kinematic
transport: {id: zmq_radio, params: {lattency: 0.05}}
