# a bare word
# expect-at: 4:1
# expect: expected a mapping of keys at the top level, found a scalar
hello
