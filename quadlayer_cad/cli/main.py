"""``quadlayer``: entry point and exit codes.

Exit codes: 0 success; 1 user error (bad arguments, bad model, bad geometry or
size: one line on stderr, no traceback); 2 internal error (a bug: please report
the traceback, printed with QUADLAYER_DEBUG=1).
"""

from __future__ import annotations

import argparse
import os
import sys
import traceback

from ..errors import QuadLayerError
from . import mesh as mesh_command
from . import sweep as sweep_command

__all__ = ["main", "EXIT_OK", "EXIT_USER_ERROR", "EXIT_INTERNAL_ERROR"]

EXIT_OK, EXIT_USER_ERROR, EXIT_INTERNAL_ERROR = 0, 1, 2


class _UsageError(Exception):
    pass


class _Parser(argparse.ArgumentParser):
    def error(self, message: str):  # exit code 1, not argparse's 2
        raise _UsageError(f"{self.prog}: {message}")


def build_parser() -> argparse.ArgumentParser:
    from .. import __version__

    parser = _Parser(prog="quadlayer", description="Layered quadrilateral meshes of narrow CAD faces (Quad-Layer).")
    parser.add_argument("--version", action="version", version=f"quadlayer_cad {__version__}")
    commands = parser.add_subparsers(dest="command", parser_class=_Parser, required=True)
    mesh_command.add_parser(commands)
    sweep_command.add_parser(commands)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run the command line; returns the exit code."""
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
        return args.run(args)
    except _UsageError as exc:
        print(exc, file=sys.stderr)
        return EXIT_USER_ERROR
    except QuadLayerError as exc:
        print(f"quadlayer: error: {exc}", file=sys.stderr)
        return EXIT_USER_ERROR
    except KeyboardInterrupt:
        print("quadlayer: interrupted", file=sys.stderr)
        return EXIT_USER_ERROR
    except Exception as exc:  # a bug
        print(f"quadlayer: internal error: {type(exc).__name__}: {exc}", file=sys.stderr)
        if os.environ.get("QUADLAYER_DEBUG"):
            traceback.print_exc()
        else:
            print("quadlayer: set QUADLAYER_DEBUG=1 for the traceback and please report it", file=sys.stderr)
        return EXIT_INTERNAL_ERROR


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
