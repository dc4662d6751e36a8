import sys


def pytest_terminal_summary(terminalreporter):
    """Print how many random strips the property test ran (the issue asks to see the count)."""
    module = sys.modules.get("test_property")
    if module is not None:
        outcomes = module.OUTCOMES
        total = outcomes["meshed"] + outcomes["refused"]
        if total:
            terminalreporter.write_line(
                f"property test: {total} random strips, {outcomes['meshed']} meshed, "
                f"{outcomes['refused']} refused with a QuadLayerError"
            )
