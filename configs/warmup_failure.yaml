# warmup_failure: configs/warmup.yaml with r2 (a gripper) failing for good mid-mission. r1 and
# r4 are still two grippers, so the mission stays achievable: the others presume r2 failed after
# `failure_timeout` of silence, repair or re-auction what it held, and finish without it.
# `demir run configs/warmup_failure.yaml --fail r4@200` adds a second failure (then unachievable).
name: warmup_failure
mission: ../missions/warmup.yaml   # relative to this file

team:
  - {id: r1, capabilities: [camera, gripper], start: {position: [0.5, 0.5], heading: 0.0}}
  - {id: r2, capabilities: [gripper],         start: {position: [4.5, 0.5], heading: 1.57}}
  - {id: r3, capabilities: [camera],          start: {position: [0.5, 4.5], heading: -1.57}}
  - {id: r4, capabilities: [gripper],         start: {position: [4.5, 4.5], heading: 3.14}}

world: kinematic
transport:                # the ZeroMQ radio over a private inproc:// endpoint (docs/transport.md)
  id: zmq_radio
  params:
    range: 8.0            # m: beyond the 5 m x 5 m arena's 7.1 m diagonal, so every robot hears every other
    loss: 0.0             # probability: nothing lost; silence means failure
    latency: 0.0          # s: negotiation completes within one time step
tie_break: gpr
selection: dptss

agent:
  heartbeat_period: 1.0   # s
  failure_timeout: 5.0    # s

failures:
  - {robot: r2, at: 60}   # s, simulated

seed: 1
time_step: 0.05    # s
time_limit: 1800   # s, simulated
