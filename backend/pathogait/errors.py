"""The project's one error type for bad input."""


class PathogaitError(ValueError):
    """Invalid input. ``field`` names the offending parameter (dotted path) and appears in the message."""

    def __init__(self, field: str, message: str):
        self.field = field
        self.detail = message
        super().__init__(f"{field}: {message}")
