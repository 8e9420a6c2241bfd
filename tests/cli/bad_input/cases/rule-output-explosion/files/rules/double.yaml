rules:
  - id: test/double
    phase: host-api
    scope: host
    status: supported
    description: doubles every gpu_x on every pass, so the text grows 2x per pass
    repeat: true
    pattern: '\bgpu_x\b'
    replace: 'gpu_x + gpu_x'
