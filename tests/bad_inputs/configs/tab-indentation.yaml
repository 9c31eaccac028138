# a tab where YAML needs spaces
# expect-at: 5:2
# expect: not valid YAML: illegal block entry
team:
	- {id: r1}
mission:
  tasks:
    - {id: t1, type: work, relinfo: {duration: 1}}
