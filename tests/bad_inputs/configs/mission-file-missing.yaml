# a mission file that does not exist
# expect-at: 5:10
# expect: mission file 'nope.yaml' not found (looked for 
team: [{id: r1}]
mission: nope.yaml
