# a task that needs more capacity than any robot has
# expect-at: 7:35
# expect: and capacity >= 10 (reqcs), but only 0 robots of the 1 with them have that capacity
team: [{id: r1, capacity: 1}]
mission:
  tasks:
    - {id: t1, type: work, reqno: 1, reqcs: 10, relinfo: {duration: 1}}
