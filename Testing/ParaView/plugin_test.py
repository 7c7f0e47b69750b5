# SPDX-License-Identifier: GPL-3.0-or-later
"""What the pvbatch plugin tests share: a check that fails with a message, and the main
wrapper that turns failures and unexpected errors into exit status 1 (pvbatch itself would
exit 0 after an exception)."""
import sys


class CheckFailed(Exception):
    pass


def check(condition, message):
    if not condition:
        raise CheckFailed(message)


def run(main):
    try:
        status = main(sys.argv)
    except CheckFailed as failure:
        sys.stderr.write("FAILED: %s\n" % failure)
        status = 1
    except Exception:
        import traceback

        traceback.print_exc()
        sys.stderr.write("FAILED: unexpected error (traceback above)\n")
        status = 1
    sys.stdout.flush()
    sys.stderr.flush()
    if status != 0:
        sys.exit(status)
