# Runs mission.yaml with two battery-limited camera robots in the kinematic world:
#   DEMIR_PLUGIN_PATH=<build>/plugins demir run config.yaml --out out
name: battery-round
mission: mission.yaml
team:
  - {id: r1, capabilities: [camera], capacity: 2, start: {position: [0.3, 0.1], heading: 0.0}}
  - {id: r2, capabilities: [camera], capacity: 2, start: {position: [1.7, 0.1], heading: 3.14}}
world: kinematic
transport:                # the ZeroMQ radio over a private inproc:// endpoint (docs/transport.md)
  id: zmq_radio
  params:
    range: 4.0            # m: beyond the 2 m x 2 m arena's 2.8 m diagonal, so every robot hears every other
    loss: 0.0             # probability: nothing lost, so no auction waits for a timeout
    latency: 0.0          # s: a message is receivable in the instant it is sent, so negotiation completes within one time step
tie_break: gpr
selection: dptss
task_types:
  recharge: {charge_time: 2}
seed: 1
time_step: 0.05
time_limit: 600
