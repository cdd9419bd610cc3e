"""The project's two error types: an invalid request, and a core function called outside its domain."""


class InputError(ValueError):
    """The request is invalid. ``field`` names a field the request has (dotted path, or ``body``).

    Raised only by request validation (the API answers 422 naming the field); never by a computation.
    """

    def __init__(self, field: str, message: str):
        self.field = field
        self.detail = message
        super().__init__(f"{field}: {message}")


class PathogaitError(ValueError):
    """A core function was given an argument outside its domain; ``field`` names the argument.

    The CLI reports it as a usage error. In the API a request has been validated before the core runs, so one
    that escapes an analysis is a bug (500): what an analysis cannot compute is a note in its result instead.
    """

    def __init__(self, field: str, message: str):
        self.field = field
        self.detail = message
        super().__init__(f"{field}: {message}")
