# SPDX-License-Identifier: GPL-3.0-or-later
"""What the pvbatch plugin tests share: a check that fails with a message, loading the
plugin into a namespace, and the main wrapper that turns failures and unexpected errors into
exit status 1 (pvbatch itself would exit 0 after an exception)."""
import sys


class CheckFailed(Exception):
    pass


def check(condition, message):
    if not condition:
        raise CheckFailed(message)


def load_plugin(argv, namespace, proxies):
    """Loads the plugin named by argv[1] into namespace; checks that it defines proxies."""
    from paraview.simple import LoadPlugin
    try:
        LoadPlugin(argv[1], remote=False, ns=namespace)
    except Exception as error:
        raise CheckFailed("could not load the plugin %s: %s" % (argv[1], error))
    for name in proxies:
        check(name in namespace, "the plugin defines no %s" % name)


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
