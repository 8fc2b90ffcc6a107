# expect: the file is empty
# line: 0
# A world file with nothing but comments in it.
