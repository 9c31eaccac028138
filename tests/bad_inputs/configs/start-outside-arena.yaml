# a start outside the arena
# expect-at: 4:8
# expect: robot 'r1' starts at [50, 50], outside the arena
team: [{id: r1, start: {position: [50, 50]}}]
mission:
  arena: {size: [5, 5]}
  tasks: [{id: t1, type: work, relinfo: {duration: 1}}]
