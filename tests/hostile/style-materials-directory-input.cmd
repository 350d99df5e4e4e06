# expect: 1 tests/hostile: cannot read the materials file: Is a directory
materials --file tests/hostile
