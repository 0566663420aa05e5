# field: [1, 2]
# message: expected a name as the key (one of: name, description
name: bad
[1, 2]: 3
duration_s: 1
