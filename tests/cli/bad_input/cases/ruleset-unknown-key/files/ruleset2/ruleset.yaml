name: typo
default_target: test-cpu
phasess: [builtins]
phases: [builtins]
