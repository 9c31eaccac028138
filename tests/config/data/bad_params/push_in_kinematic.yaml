# A push in a world where nothing moves when pushed: reqno would rise until the time limit.
mission:
  zones: [{id: dock, center: [4, 4], size: [0.4, 0.4]}]
  objects: [{id: box, kind: box, pose: {position: [2, 2]}, size: [0.1, 0.1]}]
  tasks: [{id: shove, type: push, relinfo: {object: box, target: dock}}]
team: [{id: r1}]
world: kinematic
