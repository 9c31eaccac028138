# Fig. 3/4 on box2d: two gripper robots and one camera robot. The robots run at twice a
# Khepera II's 0.075 m/s (max_wheel_speed 20 rad/s, max_speed 0.15 m/s) to keep the run short
# in simulated time; nothing else is changed.
name: paper_fig3
mission: ../missions/paper_fig3.yaml

team:
  - {id: k1, capabilities: [gripper], max_speed: 0.15, start: {position: [0.3, 0.4], heading: 0.0}}
  - {id: k2, capabilities: [gripper], max_speed: 0.15, start: {position: [0.3, 1.0], heading: 0.0}}
  - {id: k3, capabilities: [camera],  max_speed: 0.15, start: {position: [0.3, 1.6], heading: 0.0}}

world:
  id: box2d
  params:
    max_wheel_speed: 20   # rad/s: 0.15 m/s
transport:                # the ZeroMQ radio over a private inproc:// endpoint (docs/transport.md)
  id: zmq_radio
  params:
    range: 4.0            # m: beyond the 2 m x 2 m arena's 2.8 m diagonal, so every robot hears every other
    loss: 0.0             # probability: nothing lost, so no auction waits for a timeout
    latency: 0.0          # s: a message is receivable in the instant it is sent, so negotiation completes within one time step
tie_break: gpr
selection: dptss

seed: 1
time_step: 0.02   # s
time_limit: 600   # s, simulated
