# a task without an id
# expect-at: 5:5
# expect: missing required field 'id': expected a string
tasks:
  - {type: work}
