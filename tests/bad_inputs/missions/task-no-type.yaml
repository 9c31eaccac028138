# a task without a type
# expect-at: 5:5
# expect: missing required field 'type': expected a string
tasks:
  - {id: t1}
