"""rcmsim's exceptions, one per exit-code category of the command line (docs/python.md)."""


class RcmsimError(Exception):
    """Base of rcmsim's own exceptions."""

    exit_code = 1


class ScenarioError(RcmsimError, ValueError):
    """Bad input (exit code 2): a scenario, an override, a URDF or a world model.

    The message is the command line's one line, ``<file>: <key>: <problem>``. ``file``, ``key``
    (the dotted key path, or None) and ``line`` (1-based, or None) say where.
    """

    exit_code = 2

    def __init__(self, message, file="", key=None, line=None):
        super().__init__(message)
        self.file = file
        self.key = key
        self.line = line


class RunAborted(RcmsimError):
    """A run that did not complete (exit code 3): the watchdog, a failed plant step, a bad
    command. ``result`` is the partial Result, marked as the command line marks it."""

    exit_code = 3

    def __init__(self, message, result):
        super().__init__(message)
        self.result = result
