# warmup: four robots with mixed capabilities on missions/warmup.yaml, in the kinematic world
# over the ZeroMQ radio (lossless, instant, everyone in range): the smallest run that exercises
# coalitions, dependencies and the DPTSS selection. `demir validate configs/warmup.yaml` checks it.
name: warmup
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
    loss: 0.0             # probability: nothing lost, so no auction waits for a timeout
    latency: 0.0          # s: a message is receivable in the instant it is sent, so negotiation completes within one time step
tie_break: gpr
selection: dptss

agent:
  heartbeat_period: 1.0   # s
  failure_timeout: 5.0    # s

seed: 1
time_step: 0.05    # s
time_limit: 1800   # s, simulated; the mission needs a few minutes
