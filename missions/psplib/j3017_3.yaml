# demir run config converted from PSPLIB j3017_3 (see docs/psplib.md).
# 30 jobs; capacities 10 12 5 11 -> 38 robots; horizon 166. One period is one simulated second.
name: j3017_3
seed: 1
time_step: 0.1
time_limit: 1660
selection: dptss
world: {id: abstract}
transport: {id: ideal}
tie_break: {id: gpr}
team:
  - {id: r1_1, capabilities: [R1]}
  - {id: r1_2, capabilities: [R1]}
  - {id: r1_3, capabilities: [R1]}
  - {id: r1_4, capabilities: [R1]}
  - {id: r1_5, capabilities: [R1]}
  - {id: r1_6, capabilities: [R1]}
  - {id: r1_7, capabilities: [R1]}
  - {id: r1_8, capabilities: [R1]}
  - {id: r1_9, capabilities: [R1]}
  - {id: r1_10, capabilities: [R1]}
  - {id: r2_1, capabilities: [R2]}
  - {id: r2_2, capabilities: [R2]}
  - {id: r2_3, capabilities: [R2]}
  - {id: r2_4, capabilities: [R2]}
  - {id: r2_5, capabilities: [R2]}
  - {id: r2_6, capabilities: [R2]}
  - {id: r2_7, capabilities: [R2]}
  - {id: r2_8, capabilities: [R2]}
  - {id: r2_9, capabilities: [R2]}
  - {id: r2_10, capabilities: [R2]}
  - {id: r2_11, capabilities: [R2]}
  - {id: r2_12, capabilities: [R2]}
  - {id: r3_1, capabilities: [R3]}
  - {id: r3_2, capabilities: [R3]}
  - {id: r3_3, capabilities: [R3]}
  - {id: r3_4, capabilities: [R3]}
  - {id: r3_5, capabilities: [R3]}
  - {id: r4_1, capabilities: [R4]}
  - {id: r4_2, capabilities: [R4]}
  - {id: r4_3, capabilities: [R4]}
  - {id: r4_4, capabilities: [R4]}
  - {id: r4_5, capabilities: [R4]}
  - {id: r4_6, capabilities: [R4]}
  - {id: r4_7, capabilities: [R4]}
  - {id: r4_8, capabilities: [R4]}
  - {id: r4_9, capabilities: [R4]}
  - {id: r4_10, capabilities: [R4]}
  - {id: r4_11, capabilities: [R4]}
mission:
  mission: {name: j3017_3, description: "PSPLIB j3017_3 (converted)"}
  tasks:
    - {id: j2, type: work, slots: [{capabilities: [R1], count: 7}], relinfo: {duration: 7}}
    - {id: j3, type: work, slots: [{capabilities: [R2], count: 3}], relinfo: {duration: 10}}
    - {id: j4, type: work, slots: [{capabilities: [R4], count: 10}], relinfo: {duration: 3}}
    - {id: j5, type: work, slots: [{capabilities: [R2], count: 9}], deps: [j2], relinfo: {duration: 10}}
    - {id: j6, type: work, slots: [{capabilities: [R4], count: 4}], deps: [j5], relinfo: {duration: 5}}
    - {id: j7, type: work, slots: [{capabilities: [R2], count: 3}], deps: [j6], relinfo: {duration: 2}}
    - {id: j8, type: work, slots: [{capabilities: [R4], count: 7}], deps: [j5], relinfo: {duration: 10}}
    - {id: j9, type: work, slots: [{capabilities: [R4], count: 3}], deps: [j6], relinfo: {duration: 9}}
    - {id: j10, type: work, slots: [{capabilities: [R3], count: 3}], deps: [j8], relinfo: {duration: 9}}
    - {id: j11, type: work, slots: [{capabilities: [R3], count: 2}], deps: [j6], relinfo: {duration: 8}}
    - {id: j12, type: work, slots: [{capabilities: [R2], count: 1}], deps: [j5], relinfo: {duration: 2}}
    - {id: j13, type: work, slots: [{capabilities: [R2], count: 9}], deps: [j2], relinfo: {duration: 4}}
    - {id: j14, type: work, slots: [{capabilities: [R2], count: 1}], deps: [j13], relinfo: {duration: 8}}
    - {id: j15, type: work, slots: [{capabilities: [R2], count: 2}], deps: [j11, j12], relinfo: {duration: 1}}
    - {id: j16, type: work, slots: [{capabilities: [R4], count: 8}], deps: [j9, j11], relinfo: {duration: 1}}
    - {id: j17, type: work, slots: [{capabilities: [R4], count: 3}], deps: [j4, j9], relinfo: {duration: 9}}
    - {id: j18, type: work, slots: [{capabilities: [R2], count: 3}], deps: [j3, j7], relinfo: {duration: 7}}
    - {id: j19, type: work, slots: [{capabilities: [R1], count: 10}], deps: [j16, j17], relinfo: {duration: 2}}
    - {id: j20, type: work, slots: [{capabilities: [R2], count: 1}], deps: [j10, j12], relinfo: {duration: 3}}
    - {id: j21, type: work, slots: [{capabilities: [R4], count: 6}], deps: [j15, j19, j20], relinfo: {duration: 1}}
    - {id: j22, type: work, slots: [{capabilities: [R4], count: 4}], deps: [j13], relinfo: {duration: 8}}
    - {id: j23, type: work, slots: [{capabilities: [R1], count: 10}], deps: [j15, j16], relinfo: {duration: 4}}
    - {id: j24, type: work, slots: [{capabilities: [R4], count: 1}], deps: [j15, j19, j22], relinfo: {duration: 3}}
    - {id: j25, type: work, slots: [{capabilities: [R4], count: 5}], deps: [j21, j23, j24], relinfo: {duration: 8}}
    - {id: j26, type: work, slots: [{capabilities: [R1], count: 10}], deps: [j12, j18, j19], relinfo: {duration: 10}}
    - {id: j27, type: work, slots: [{capabilities: [R3], count: 3}], deps: [j17, j18, j22], relinfo: {duration: 5}}
    - {id: j28, type: work, slots: [{capabilities: [R2], count: 10}], deps: [j4, j10, j23], relinfo: {duration: 1}}
    - {id: j29, type: work, slots: [{capabilities: [R2], count: 5}], deps: [j11, j14, j27], relinfo: {duration: 8}}
    - {id: j30, type: work, slots: [{capabilities: [R3], count: 5}], deps: [j10, j26, j27], relinfo: {duration: 1}}
    - {id: j31, type: work, slots: [{capabilities: [R1], count: 5}], deps: [j18, j25, j28], relinfo: {duration: 7}}
