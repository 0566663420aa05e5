# field: terrain.{a: 1}
# message: expected a name as the key (one of: friction, features), got a mapping
name: bad
duration_s: 1
terrain:
  {a: 1}: flat
