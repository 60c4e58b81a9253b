"""Running many tasks: one evaluation, batch runs (where they run: redopt.executor)."""
