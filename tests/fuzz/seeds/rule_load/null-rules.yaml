rules: ~
