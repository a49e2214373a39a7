"""Errors the command line reports with exit status 2 (kept apart so every module shares one class)."""


class UsageError(Exception):
    """Bad arguments: an unknown law, parameter or scenario, or a value that breaks a rule."""
