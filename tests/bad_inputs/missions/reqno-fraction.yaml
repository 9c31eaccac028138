# a fraction of a robot
# expect-at: 5:33
# expect: 'reqno': expected an integer, found '1.5'
tasks:
  - {id: t1, type: work, reqno: 1.5}
