# A small, stable ruleset for the bad-input cases: their expected messages must not change when the
# built-in gpucoder rules do. Cases that test rule loading add files with --extra-rules.
name: bad-input
description: minimal ruleset for tests/cli/bad_input
phases: [builtins, host-api]
rule_dirs: [rules]
default_target: test-cpu
