# SPDX-License-Identifier: MIT
"""pytest's set-up for the module's tests.

With OVALDEM_REQUIRE_TEST_DEPS=1 in the environment (what `bash build.sh
test`, and so CI, sets through CMake's OVALDEM_REQUIRE_TEST_DEPS) a test
skipped for a missing dependency (pytest.importorskip) fails instead, naming
it: a machine without pandas or nbformat would otherwise pass the suite with
those tests never run.
"""
import os

import pytest


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    report = outcome.get_result()
    if report.skipped and os.environ.get("OVALDEM_REQUIRE_TEST_DEPS") == "1":
        reason = report.longrepr[2] if isinstance(report.longrepr, tuple) else str(report.longrepr)
        report.outcome = "failed"
        report.longrepr = f"skipped where every test dependency is required (OVALDEM_REQUIRE_TEST_DEPS=1): {reason}"
