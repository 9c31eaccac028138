# no mission
# expect-at: 4:1
# expect: missing required field 'mission'
team: [{id: r1}]
