# A robot file with a non-scalar key on line 4: the error names this file, line 4, the field
# `[1, 2]` and what a key must be (tests/cli/run_bad_input.sh, RobotModel tests).
name: bad
[1, 2]: 3
