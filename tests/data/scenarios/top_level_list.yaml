# field:
# message: expected a mapping of scenario fields
- name: bad
- duration_s: 5
