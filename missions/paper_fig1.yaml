# The paper's Fig. 1 experiment (Sariel, Balch, Erdogan): pick-up and delivery of 20 items at
# fixed locations in a 5 m x 5 m arena, each delivered to the centre. Robots start at random
# poses (from the run's seed). The item positions were drawn once and are fixed here.
mission:
  name: paper_fig1
  description: 20 items delivered to the centre

arena:
  size: [5, 5]        # m
  walls: true

objects:
  - {id: item01, kind: item, pose: {position: [4.2, 3.28]}}
  - {id: item02, kind: item, pose: {position: [3.62, 4.2]}}
  - {id: item03, kind: item, pose: {position: [1.49, 3.07]}}
  - {id: item04, kind: item, pose: {position: [4.2, 4.06]}}
  - {id: item05, kind: item, pose: {position: [2.81, 1.11]}}
  - {id: item06, kind: item, pose: {position: [2.13, 4.57]}}
  - {id: item07, kind: item, pose: {position: [0.83, 1.74]}}
  - {id: item08, kind: item, pose: {position: [4.39, 2.29]}}
  - {id: item09, kind: item, pose: {position: [1.28, 1.73]}}
  - {id: item10, kind: item, pose: {position: [4.22, 1.81]}}
  - {id: item11, kind: item, pose: {position: [3.78, 2.47]}}
  - {id: item12, kind: item, pose: {position: [0.74, 2.81]}}
  - {id: item13, kind: item, pose: {position: [0.55, 0.8]}}
  - {id: item14, kind: item, pose: {position: [1.2, 3.31]}}
  - {id: item15, kind: item, pose: {position: [1.59, 3.3]}}
  - {id: item16, kind: item, pose: {position: [1.09, 0.89]}}
  - {id: item17, kind: item, pose: {position: [0.5, 3.36]}}
  - {id: item18, kind: item, pose: {position: [4.01, 1.32]}}
  - {id: item19, kind: item, pose: {position: [1.4, 0.45]}}
  - {id: item20, kind: item, pose: {position: [3.11, 1.66]}}

zones:
  - {id: centre, center: [2.5, 2.5], size: [0.6, 0.6]}

tasks:
  - id: deliver01
    type: deliver
    reqcap: [gripper]
    relinfo: {object: item01, target: centre}
  - id: deliver02
    type: deliver
    reqcap: [gripper]
    relinfo: {object: item02, target: centre}
  - id: deliver03
    type: deliver
    reqcap: [gripper]
    relinfo: {object: item03, target: centre}
  - id: deliver04
    type: deliver
    reqcap: [gripper]
    relinfo: {object: item04, target: centre}
  - id: deliver05
    type: deliver
    reqcap: [gripper]
    relinfo: {object: item05, target: centre}
  - id: deliver06
    type: deliver
    reqcap: [gripper]
    relinfo: {object: item06, target: centre}
  - id: deliver07
    type: deliver
    reqcap: [gripper]
    relinfo: {object: item07, target: centre}
  - id: deliver08
    type: deliver
    reqcap: [gripper]
    relinfo: {object: item08, target: centre}
  - id: deliver09
    type: deliver
    reqcap: [gripper]
    relinfo: {object: item09, target: centre}
  - id: deliver10
    type: deliver
    reqcap: [gripper]
    relinfo: {object: item10, target: centre}
  - id: deliver11
    type: deliver
    reqcap: [gripper]
    relinfo: {object: item11, target: centre}
  - id: deliver12
    type: deliver
    reqcap: [gripper]
    relinfo: {object: item12, target: centre}
  - id: deliver13
    type: deliver
    reqcap: [gripper]
    relinfo: {object: item13, target: centre}
  - id: deliver14
    type: deliver
    reqcap: [gripper]
    relinfo: {object: item14, target: centre}
  - id: deliver15
    type: deliver
    reqcap: [gripper]
    relinfo: {object: item15, target: centre}
  - id: deliver16
    type: deliver
    reqcap: [gripper]
    relinfo: {object: item16, target: centre}
  - id: deliver17
    type: deliver
    reqcap: [gripper]
    relinfo: {object: item17, target: centre}
  - id: deliver18
    type: deliver
    reqcap: [gripper]
    relinfo: {object: item18, target: centre}
  - id: deliver19
    type: deliver
    reqcap: [gripper]
    relinfo: {object: item19, target: centre}
  - id: deliver20
    type: deliver
    reqcap: [gripper]
    relinfo: {object: item20, target: centre}
