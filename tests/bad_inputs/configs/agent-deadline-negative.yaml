# a negative auction deadline
# expect-at: 8:27
# expect: 'auction_deadline': expected a non-negative number (s), found -1
team: [{id: r1}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
agent: {auction_deadline: -1}
