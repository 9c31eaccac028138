# NaN in an extent
# expect-at: 4:16
# expect: 'size': expected a finite number (m)
arena: {size: [.nan, 5]}
tasks:
  - {id: t1, type: work, relinfo: {duration: 1}}
