# NaN for a consumable amount
# expect-at: 5:33
# expect: 'reqcs': expected a finite number (capacity units), found .nan
tasks:
  - {id: t1, type: work, reqcs: .nan}
