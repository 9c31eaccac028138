# a comma in an id (ids are CSV columns)
# expect-at: 5:10
# expect: task id 'a,b' must not contain spaces, commas, quotes or control characters
tasks:
  - {id: "a,b", type: work}
