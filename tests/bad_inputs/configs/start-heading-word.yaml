# a word for a heading
# expect-at: 4:52
# expect: 'heading': expected a number (rad), found 'north'
team: [{id: r1, start: {position: [1, 1], heading: north}}]
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
