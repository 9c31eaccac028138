# a word for a count
# expect-at: 4:26
# expect: 'count': expected an integer, found 'four'
team: {generate: {count: four}}
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
