# two zones with one id
# expect-at: 6:10
# expect: duplicate zone id 'z' (first declared at 
zones:
  - {id: z, center: [1, 1]}
  - {id: z, center: [2, 2]}
tasks:
  - {id: t1, type: work, relinfo: {duration: 1}}
