# a mapping for dependencies
# expect-at: 5:32
# expect: 'deps': expected a string or a list of strings, found a mapping
tasks:
  - {id: t1, type: work, deps: {a: b}}
