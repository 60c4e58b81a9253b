"""Running many tasks: where evaluations run (executor), one evaluation, batch runs."""
