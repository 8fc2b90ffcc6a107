# expect: expected a map of keys, got 'open water please'
# line: 3
open water please
