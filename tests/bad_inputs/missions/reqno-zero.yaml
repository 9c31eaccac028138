# a task for no robot
# expect-at: 5:33
# expect: reqno must be at least 1, found 0
tasks:
  - {id: t1, type: work, reqno: 0}
