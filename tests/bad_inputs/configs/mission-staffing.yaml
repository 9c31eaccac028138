# a task no robot of the team can do
# expect-at: 7:36
# expect: task 't1' needs 1 robot with [gripper], but no robot of the team has them; no robot has 'gripper'
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, reqcap: gripper, relinfo: {duration: 1}}
