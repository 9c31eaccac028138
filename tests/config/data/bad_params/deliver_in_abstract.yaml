# A gripper task in a world without space or gripper: it would be "achieved" at once, falsely.
mission:
  zones: [{id: dock, center: [4, 4], size: [0.4, 0.4]}]
  objects: [{id: can, kind: item, pose: {position: [1, 1]}}]
  tasks: [{id: bring, type: deliver, relinfo: {object: can, target: dock}}]
team: [{id: r1, capabilities: [gripper]}]
world: abstract
