# more robots than any team
# expect-at: 5:33
# expect: reqno 1000000 is more than 100000
tasks:
  - {id: t1, type: work, reqno: 1000000}
