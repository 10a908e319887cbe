"""Restarting a figure script under Debian's interpreter, whose numpy and matplotlib the
set-up installs, when the first python3 on PATH lacks them."""
import os
import sys

DEBIAN_PYTHON = "/usr/bin/python3"


def reexec_or_exit(tool, error):
    """Restart this script under Debian's python3 once; exit with a clear message otherwise."""
    guard = "SACHER_" + tool.upper() + "_REEXEC"
    here = os.path.realpath(sys.executable or "")
    if (os.environ.get(guard) is None and os.path.exists(DEBIAN_PYTHON)
            and os.path.realpath(DEBIAN_PYTHON) != here):
        os.environ[guard] = "1"
        os.execv(DEBIAN_PYTHON, [DEBIAN_PYTHON] + sys.argv)
    sys.exit(f"{tool}: error: {error} (interpreter {sys.executable}); install Debian's "
             f"python3-numpy and python3-matplotlib and run with {DEBIAN_PYTHON}")
