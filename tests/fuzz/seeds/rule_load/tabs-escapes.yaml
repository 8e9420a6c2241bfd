rules:
  - id: x/y
    pattern: "\xff\x00\u0000"
	phase: tab
