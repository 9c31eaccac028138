# Contract fixture for the patrol task type (demir_task_type_contract --fixture).
arena: {size: [2, 2]}
zones:
  - {id: dock, center: [0.5, 0.5], size: [0.3, 0.3]}
  - {id: gate, center: [1.5, 1.5], size: [0.3, 0.3]}
objects:
  - {id: crate, kind: box, pose: {position: [1.0, 0.3]}}
valid:
  id: round
  type: patrol
  reqno: 2
  relinfo: {route: [dock, [1.5, 0.5], gate], laps: 2, watch: crate}
invalid:
  - error: "a patrol needs relinfo 'route'"
    task: {id: no-route, type: patrol, relinfo: {laps: 1}}
  - error: "unknown zone 'nowhere'"
    task: {id: bad-zone, type: patrol, relinfo: {route: [dock, nowhere]}}
  - error: "outside the arena"
    task: {id: far, type: patrol, relinfo: {route: [[3.0, 1.0]]}}
  - error: "must be >= 1"
    task: {id: no-laps, type: patrol, relinfo: {route: [dock], laps: 0}}
  - error: "unknown object 'ghost'"
    task: {id: ghost, type: patrol, relinfo: {route: [dock], watch: ghost}}
  - error: "rout"
    task: {id: typo, type: patrol, relinfo: {rout: [dock]}}
world: kinematic
time_limit: 300
