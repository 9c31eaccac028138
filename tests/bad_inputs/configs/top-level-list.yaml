# a list where a mapping is expected
# expect-at: 4:1
# expect: expected a mapping of keys at the top level, found a list
- team
- mission
