# a position with one number
# expect-at: 4:35
# expect: 'position': expected [x, y] in metres, found a list
team: [{id: r1, start: {position: [1]}}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
