# Fig. 1 on box2d: five gripper robots placed at random from the seed. Robots at twice a
# Khepera II's speed (max_wheel_speed 20 rad/s, max_speed 0.15 m/s) to keep the run short.
name: paper_fig1
mission: ../missions/paper_fig1.yaml

team:
  - {id: r1, capabilities: [gripper], max_speed: 0.15}
  - {id: r2, capabilities: [gripper], max_speed: 0.15}
  - {id: r3, capabilities: [gripper], max_speed: 0.15}
  - {id: r4, capabilities: [gripper], max_speed: 0.15}
  - {id: r5, capabilities: [gripper], max_speed: 0.15}

world:
  id: box2d
  params:
    max_wheel_speed: 20   # rad/s: 0.15 m/s
transport:                # the ZeroMQ radio over a private inproc:// endpoint (docs/transport.md)
  id: zmq_radio
  params:
    range: 8.0            # m: beyond the 5 m x 5 m arena's 7.1 m diagonal, so every robot hears every other
    loss: 0.0             # probability: nothing lost, so no auction waits for a timeout
    latency: 0.0          # s: a message is receivable in the instant it is sent, so negotiation completes within one time step
tie_break: gpr
selection: dptss

seed: 1   # any seed: 1-3 are tested on box2d and ode (tests/scenarios), 1-16 were run by hand
time_step: 0.02   # s
time_limit: 1800  # s, simulated
