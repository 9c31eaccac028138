# A mission whose tasks wait for each other: refused with the cycle printed.
tasks:
  - {id: a, type: work, deps: [b]}
  - {id: b, type: work, deps: [a]}
