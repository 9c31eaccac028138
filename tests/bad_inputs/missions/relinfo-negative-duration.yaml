# a negative duration, refused by the work task type
# expect-at: 5:46
# expect: 'duration': expected a non-negative number (s), found -2
tasks:
  - {id: t1, type: work, relinfo: {duration: -2}}
