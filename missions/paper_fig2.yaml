# The paper's Fig. 2 experiment (Sariel, Balch, Erdogan): five robots; two items carried by
# gripper robots, two boxes pushed, one of them heavy enough that one robot cannot move it and
# two can (box2d: friction 0.15 × 0.5 kg × g ≈ 0.74 N against 0.5 N of drive per robot).
mission:
  name: paper_fig2
  description: two deliveries and two pushes, one push for a coalition of two

arena:
  size: [3, 3]        # m
  walls: true

objects:
  - {id: item_a, kind: item, pose: {position: [0.6, 2.2]}}
  - {id: item_b, kind: item, pose: {position: [2.4, 2.2]}}
  - {id: light,  kind: box,  pose: {position: [1.0, 1.0]}, size: [0.1, 0.1], mass: 0.05, friction: 0.3}
  - {id: heavy,  kind: box,  pose: {position: [2.0, 1.0]}, size: [0.2, 0.2], mass: 0.5, friction: 0.15}

zones:
  - {id: dock,  center: [1.5, 2.6], size: [0.3, 0.3]}
  - {id: light_goal, center: [1.0, 1.6], size: [0.3, 0.3]}

tasks:
  - id: deliver_a
    type: deliver
    reqcap: [gripper]
    relinfo: {object: item_a, target: dock}

  - id: deliver_b
    type: deliver
    reqcap: [gripper]
    relinfo: {object: item_b, target: dock}

  - id: push_light
    type: push
    relinfo: {object: light, target: light_goal}

  - id: push_heavy
    type: push
    reqno: 2
    relinfo: {object: heavy, target: [2.5, 1.0], tolerance: 0.08}
