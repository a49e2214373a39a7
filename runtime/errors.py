"""Errors the command line reports as one line (kept apart so every module shares one class)."""


class UsageError(Exception):
    """Bad arguments: an unknown law, parameter or scenario, or a value that breaks a rule (exit 2)."""


class SimulationFailed(Exception):
    """A simulation that started and stopped early (exit 3): the message names the law, the time
    and the cause; the samples up to that time and the state reached were saved (``.out``)."""

    def __init__(self, msg: str, out=None):
        super().__init__(msg)
        self.out = out
