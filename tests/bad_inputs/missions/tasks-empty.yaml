# a mission of nothing
# expect-at: 4:8
# expect: a mission needs at least one task under 'tasks'
tasks: []
