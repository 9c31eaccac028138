# a word for the task list
# expect-at: 4:8
# expect: 'tasks': expected a list, found a scalar
tasks: many
