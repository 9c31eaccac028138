# The warehouse order with three robots in the kinematic world and an ideal network:
#   demir validate examples/warehouse/config.yaml
#   demir run examples/warehouse/config.yaml --out out/warehouse
name: warehouse
mission: mission.yaml
team:
  - {id: r1, capabilities: [gripper],         capacity: 100, start: {position: [0.3, 0.3], heading: 0.0}}
  - {id: r2, capabilities: [gripper, camera], capacity: 100, start: {position: [3.7, 2.7], heading: 3.14}}
  - {id: r3, capabilities: [camera],          capacity: 100, start: {position: [0.3, 2.7], heading: 0.0}}
world: kinematic
transport: ideal
tie_break: gpr
selection: dptss
cost_functions:
  work: {id: travel-time}
seed: 7
time_step: 0.05
time_limit: 900
