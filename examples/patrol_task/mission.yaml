# A small night watch: two robots patrol the dock and the gate while the crate must stay put,
# then one inspects the dock (a shipped `work` task) once the patrol is done.
mission: {name: night-watch, description: "patrol task type example (docs/sdk.md)"}
arena: {size: [2, 2]}
zones:
  - {id: dock, center: [0.5, 0.5], size: [0.3, 0.3]}
  - {id: gate, center: [1.5, 1.5], size: [0.3, 0.3]}
objects:
  - {id: crate, kind: box, pose: {position: [1.0, 0.3]}}
tasks:
  - id: round
    type: patrol
    reqcap: camera
    reqno: 2
    relinfo: {route: [dock, [1.5, 0.5], gate], laps: 1, watch: crate}
  - id: check-dock
    type: work
    reqcap: camera
    deps: [round]
    relinfo: {duration: 5, location: [0.5, 0.6]}
