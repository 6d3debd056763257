"""The exceptions of the flotilla package."""


class FlotillaError(Exception):
    """An error Flotilla reports: its text is what the command line prints after
    ``flotilla: error:``.

    Attributes:
        file: the diagram (or other) file the error is in, or None.
        pointer: the JSON pointer of the offending value in that file ("/blocks/3/params/gain"),
            or None.
    """

    def __init__(self, message, file=None, pointer=None):
        super().__init__(message)
        self.file = file
        self.pointer = pointer


class DiagramError(FlotillaError, ValueError):
    """A problem with a diagram (its JSON, parameters, wiring, solver settings), a sweep
    file or the arguments given: raised before anything runs. ``file`` and ``pointer``
    locate it when it is at one place of one file."""


class SolverError(FlotillaError, RuntimeError):
    """The integration failed (the solver gave up, a state became non-finite).

    Attributes:
        result: the partial Result, with every row logged up to the failure.
    """

    def __init__(self, message, result=None):
        super().__init__(message)
        self.result = result


class RunInterrupted(KeyboardInterrupt):
    """Ctrl-C (SIGINT) during a run, a comparison or a sweep: a KeyboardInterrupt that
    carries what was done.

    Attributes:
        result: the partial Result (Comparison, Sweep) with everything logged until the
            signal.
    """

    def __init__(self, message, result=None):
        super().__init__(message)
        self.result = result


for _cls in (FlotillaError, DiagramError, SolverError, RunInterrupted):
    _cls.__module__ = "flotilla"
