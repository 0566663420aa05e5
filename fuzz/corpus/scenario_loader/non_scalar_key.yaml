name: bad
[1, 2]: 3
duration_s: 1
