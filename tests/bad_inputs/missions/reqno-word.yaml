# a word for a count
# expect-at: 5:33
# expect: 'reqno': expected an integer, found 'two'
tasks:
  - {id: t1, type: work, reqno: two}
