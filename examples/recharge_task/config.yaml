# Runs mission.yaml with two battery-limited camera robots in the kinematic world:
#   DEMIR_PLUGIN_PATH=<build>/plugins demir run config.yaml --out out
name: battery-round
mission: mission.yaml
team:
  - {id: r1, capabilities: [camera], capacity: 2, start: {position: [0.3, 0.1], heading: 0.0}}
  - {id: r2, capabilities: [camera], capacity: 2, start: {position: [1.7, 0.1], heading: 3.14}}
world: kinematic
transport: ideal
tie_break: gpr
selection: dptss
task_types:
  recharge: {charge_time: 2}
seed: 1
time_step: 0.05
time_limit: 600
