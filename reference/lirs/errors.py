"""The one exception type the command line turns into a message and a non-zero exit."""


class LirsError(Exception):
    """Bad input or an impossible request, reported to the user in one line."""
