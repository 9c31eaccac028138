# warmup: a small scheduling mission of six `work` tasks in a 5 m x 5 m arena.
# Two tasks need a coalition of two grippers (reqno 2); the dependencies form a DAG of depth 4:
#
#   survey ──> inspect_west ──┐
#                             ├──> photograph ──┐
#   clear_path ───────────────┤                 ├──> report
#                             └──> assemble ────┘
#
# Durations are seconds of joint work once the coalition is at the location; at the default
# 0.075 m/s, crossing the arena diagonally takes about 90 s, so travel matters as much as work.
mission:
  name: warmup
  description: Six interrelated work tasks, two of them for a coalition of two robots

arena:
  size: [5, 5]        # m
  walls: true

tasks:
  - id: survey
    type: work
    reqcap: [camera]
    relinfo: {duration: 20, location: [1.0, 4.0]}

  - id: clear_path
    type: work
    reqcap: [gripper]
    reqno: 2
    relinfo: {duration: 30, location: [2.5, 2.5]}

  - id: inspect_west
    type: work
    reqcap: [camera]
    deps: [survey]
    relinfo: {duration: 15, location: [1.0, 1.0]}

  - id: assemble
    type: work
    reqcap: [gripper]
    reqno: 2
    deps: [clear_path]
    relinfo: {duration: 40, location: [3.5, 3.5]}

  - id: photograph
    type: work
    reqcap: [camera]
    deps: [clear_path, inspect_west]
    relinfo: {duration: 10, location: [3.5, 1.0]}

  - id: report
    type: work          # any robot can write the report
    deps: [assemble, photograph]
    relinfo: {duration: 5, location: [2.5, 0.5]}
