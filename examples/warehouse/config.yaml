# The warehouse order with three robots in the kinematic world, over the ZeroMQ radio:
#   demir validate examples/warehouse/config.yaml
#   demir run examples/warehouse/config.yaml --out out/warehouse
name: warehouse
mission: mission.yaml
team:
  - {id: r1, capabilities: [gripper],         capacity: 100, start: {position: [0.3, 0.3], heading: 0.0}}
  - {id: r2, capabilities: [gripper, camera], capacity: 100, start: {position: [3.7, 2.7], heading: 3.14}}
  - {id: r3, capabilities: [camera],          capacity: 100, start: {position: [0.3, 2.7], heading: 0.0}}
world: kinematic
transport:                # the ZeroMQ radio over a private inproc:// endpoint (docs/transport.md)
  id: zmq_radio
  params:
    range: 6.0            # m: beyond the 4 m x 3 m arena's 5.0 m diagonal, so every robot hears every other
    loss: 0.0             # probability: nothing lost, so no auction waits for a timeout
    latency: 0.0          # s: a message is receivable in the instant it is sent, so negotiation completes within one time step
tie_break: gpr
selection: dptss
cost_functions:
  work: {id: travel-time}
seed: 7
time_step: 0.05
time_limit: 900
