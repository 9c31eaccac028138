# Runs mission.yaml with two camera robots in the kinematic world:
#   DEMIR_PLUGIN_PATH=<build>/plugins demir run config.yaml --out out
name: night-watch
mission: mission.yaml
team:
  - {id: r1, capabilities: [camera], start: {position: [0.2, 0.2], heading: 0.0}}
  - {id: r2, capabilities: [camera], start: {position: [1.8, 0.2], heading: 3.14}}
world: kinematic
transport: ideal
tie_break: gpr
selection: dptss
task_types:
  patrol: {tolerance: 0.05}
seed: 1
time_step: 0.05
time_limit: 600
