# an empty capability name
# expect-at: 5:34
# expect: 'reqcap': a capability name must not be empty
tasks:
  - {id: t1, type: work, reqcap: ""}
