# A valid ruleset whose rule has no examples: `gc2cl rules test` must fail on it (zero ran).
name: no-examples
phases: [p]
