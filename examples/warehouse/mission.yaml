# A small warehouse order, composed only from shipped plugins: `work` tasks at locations stand
# for picking, packing, checking and loading (until the Table I types pickup/deliver/inspect
# ship). Precedence: both picks before packing, packing and the label check before loading.
mission: {name: warehouse-order, description: "two items picked, packed by two robots, checked, loaded"}
arena: {size: [4, 3]}   # no obstacles: `work` drives straight, and the kinematic world has no collisions
zones:
  - {id: shelf-a, center: [1.0, 2.2], size: [0.4, 0.3]}
  - {id: shelf-b, center: [3.0, 2.2], size: [0.4, 0.3]}
  - {id: packing, center: [2.0, 0.5], size: [0.6, 0.4]}
  - {id: dock, center: [3.6, 0.4], size: [0.5, 0.5]}
tasks:
  - {id: pick-a, type: work, reqcap: gripper, relinfo: {duration: 4, location: [1.0, 2.2]}}
  - {id: pick-b, type: work, reqcap: gripper, relinfo: {duration: 4, location: [3.0, 2.2]}}
  - id: pack
    type: work
    reqcap: gripper
    reqno: 2              # a coalition: the box needs two robots
    deps: [pick-a, pick-b]
    relinfo: {duration: 6, location: [2.0, 0.5]}
  - {id: check-label, type: work, reqcap: camera, deps: [pack], relinfo: {duration: 3, location: [2.2, 0.5]}}
  - id: load
    type: work
    reqcap: gripper
    deps: [pack, check-label]
    reqcs: 10             # battery it uses, in the team's capacity units
    relinfo: {duration: 5, location: [3.6, 0.4]}
