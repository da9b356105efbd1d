"""The test suite, one folder per pipeline stage (tests/<stage>/test_*.py).

pytest imports this file first and puts its folder on ``sys.path``, so every test module can
import the shared pieces of ``helpers`` (the checkout's folders, the guided tour's transcribed
tables in tests/data/, toolchain probes, one-kernel generation); the tests read nothing
outside the checkout.
"""
