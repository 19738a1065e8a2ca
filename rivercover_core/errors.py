"""The one exception type a user's mistake raises."""


class RiverCoverError(Exception):
    """Bad input or an impossible request; the message names the problem and the fix.

    The CLI turns it into one line on stderr and exit code 2.
    """

    exit_code = 2
