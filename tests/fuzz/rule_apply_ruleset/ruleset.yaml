# The fixed ruleset fuzz_rule_apply applies to arbitrary sources: small, but using every hole
# kind, maps, conditions, inside, sees, repeat, report-only rules and rules of one phase that can
# overlap (so the overlap check runs too).
name: fuzz-apply
phases: [qualifiers, builtins, cxx, host-api, report]
rule_dirs: [rules]
leftovers:
  - id: leftover/fuzz-marker
    scope: all
    pattern: '\bFUZZ_LEFTOVER\w*'
    message: marker left
