name: dotdot
default_target: test-cpu
phases: [builtins]
rule_dirs: [../outside]
