# capacity may be 0, not negative
# expect-at: 4:27
# expect: 'capacity': expected a non-negative number (capacity units), found -5
team: [{id: r1, capacity: -5}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
