name: dotdot
default_target: ../../outside/evil
phases: [builtins]
