"""Design-file commands: validate, schema, init, materials (being built)."""

COMMANDS: list = []
