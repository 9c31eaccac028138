# warmup: four robots with mixed capabilities on missions/warmup.yaml, in the kinematic world
# with an ideal (lossless, instant) network: the smallest run that exercises coalitions,
# dependencies and the DPTSS selection. `demir validate configs/warmup.yaml` checks it.
name: warmup
mission: ../missions/warmup.yaml   # relative to this file

team:
  - {id: r1, capabilities: [camera, gripper], start: {position: [0.5, 0.5], heading: 0.0}}
  - {id: r2, capabilities: [gripper],         start: {position: [4.5, 0.5], heading: 1.57}}
  - {id: r3, capabilities: [camera],          start: {position: [0.5, 4.5], heading: -1.57}}
  - {id: r4, capabilities: [gripper],         start: {position: [4.5, 4.5], heading: 3.14}}

world: kinematic
transport: ideal
tie_break: gpr
selection: dptss

agent:
  heartbeat_period: 1.0   # s
  failure_timeout: 5.0    # s

seed: 1
time_step: 0.05    # s
time_limit: 1800   # s, simulated; the mission needs a few minutes
