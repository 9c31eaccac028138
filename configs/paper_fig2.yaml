# Fig. 2 on box2d: five robots, two with grippers. Robots at twice a Khepera II's speed
# (max_wheel_speed 20 rad/s, max_speed 0.15 m/s) to keep the run short in simulated time.
name: paper_fig2
mission: ../missions/paper_fig2.yaml

team:
  - {id: r1, capabilities: [gripper], max_speed: 0.15, start: {position: [0.4, 1.6], heading: 0.0}}
  - {id: r2, capabilities: [gripper], max_speed: 0.15, start: {position: [2.6, 1.6], heading: 3.14}}
  - {id: r3, max_speed: 0.15, start: {position: [1.0, 0.5], heading: 1.57}}
  - {id: r4, max_speed: 0.15, start: {position: [1.6, 0.8], heading: 0.0}}
  - {id: r5, max_speed: 0.15, start: {position: [1.6, 1.2], heading: 0.0}}

world:
  id: box2d
  params:
    max_wheel_speed: 20   # rad/s: 0.15 m/s
transport:                # the ZeroMQ radio over a private inproc:// endpoint (docs/transport.md)
  id: zmq_radio
  params:
    range: 5.0            # m: beyond the 3 m x 3 m arena's 4.2 m diagonal, so every robot hears every other
    loss: 0.0             # probability: nothing lost, so no auction waits for a timeout
    latency: 0.0          # s: a message is receivable in the instant it is sent, so negotiation completes within one time step
tie_break: gpr
selection: dptss

seed: 1
time_step: 0.02   # s
time_limit: 900   # s, simulated
