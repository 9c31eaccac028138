# only comments: an empty document
# expect-at: none
# expect: empty document; expected a mapping
