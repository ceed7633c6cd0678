# SPDX-License-Identifier: Apache-2.0
"""The one exception type the command line turns into a message and a non-zero exit."""


class LirsError(Exception):
    """Bad input or an impossible request, reported to the user in one line."""


def error_line(command, message):
    """The line on stderr for an error of `lirs COMMAND`."""
    return f"lirs {command}: error: {message}"
