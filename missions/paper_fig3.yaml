# The paper's Fig. 3/4 experiment (Sariel, Balch, Erdogan): three Khepera II robots, three
# interrelated tasks in order — push a box out of the way, carry an item to the dock, inspect
# the dock with the camera. Only the gripper robots can carry, only the camera robot inspects,
# all can push.
mission:
  name: paper_fig3
  description: push -> carry -> inspect, heterogeneous Khepera II team

arena:
  size: [2, 2]        # m
  walls: true

objects:
  - {id: box,  kind: box,  pose: {position: [0.8, 1.0]}, size: [0.1, 0.1], mass: 0.05, friction: 0.3}
  - {id: item, kind: item, pose: {position: [1.4, 0.5]}}

zones:
  - {id: aside, center: [0.8, 1.6], size: [0.3, 0.3]}
  - {id: dock,  center: [1.5, 1.5], size: [0.3, 0.3]}

tasks:
  - id: push_box
    type: push
    relinfo: {object: box, target: aside}

  - id: carry
    type: deliver
    reqcap: [gripper]
    deps: [push_box]
    relinfo: {object: item, target: dock}

  - id: inspect_dock
    type: inspect
    reqcap: [camera]
    deps: [carry]
    relinfo: {region: dock, dwell: 5}
