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
transport: ideal
tie_break: gpr
selection: dptss

seed: 1
time_step: 0.02   # s
time_limit: 900   # s, simulated
