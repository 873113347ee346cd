#!/usr/bin/env python3
"""ctest entry point: runs the vtank_plot unit tests (all, or the named ones); exits 77 (ctest
SKIP_RETURN_CODE) when Debian's python3-matplotlib or python3-numpy is missing, so the test shows
as skipped."""

import os
import sys
import unittest

try:
    import matplotlib  # noqa: F401
    import numpy  # noqa: F401
except ImportError as e:
    print(f"vtank_plot tests skipped: {e.name} is not available to {sys.executable}")
    sys.exit(77)

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
if len(sys.argv) > 1:  # e.g. test_vtank_plot.CommandTest
    suite = unittest.defaultTestLoader.loadTestsFromNames(sys.argv[1:])
else:
    suite = unittest.defaultTestLoader.discover(HERE, pattern="test_*.py", top_level_dir=HERE)
result = unittest.TextTestRunner(verbosity=2).run(suite)
sys.exit(0 if result.wasSuccessful() else 1)
