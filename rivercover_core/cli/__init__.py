"""`rivercover` command line: one subcommand per stage or output, thin over the core.

A user's mistake (RiverCoverError) prints one line and exits 2; nothing is written.
"""
from __future__ import annotations

import argparse
import importlib
import json
import re
import sys
import warnings
from dataclasses import replace


from ..errors import RiverCoverError

# Modules that add subcommands: each has register(subparsers) and sets func on its parsers.
COMMAND_MODULES = [
    "rivercover_core.cli.river",
    "rivercover_core.cli.plan",
    "rivercover_core.cli.mission",
    "rivercover_core.cli.survey",
    "rivercover_core.cli.simulate",
    "rivercover_core.cli.resume",
    "rivercover_core.cli.qa",
]


def parse_lonlat(text: str) -> tuple[float, float]:
    """'LON,LAT' in WGS84 degrees (an argparse type)."""
    from ..options import parse_lonlat as parse

    try:
        return parse(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def add_quiet(parser) -> None:
    """--quiet on a subcommand too (`rivercover plan ... -q`), without hiding the top-level one."""
    parser.add_argument("--quiet", "-q", action="store_true", default=argparse.SUPPRESS, help="no progress output")


def stderr_printer(args, prefix: str):
    """A function printing `prefix: message` lines on stderr, or None with --quiet."""
    if getattr(args, "quiet", False):
        return None
    return lambda message: print(f"{prefix}: {message}", file=sys.stderr)


def add_command(sub, name: str, options, func, help: str, description: str | None = None, quiet: bool = True):
    """A subcommand whose arguments are an option table of rivercover_core.options (and --quiet), run by func."""
    parser = sub.add_parser(name, help=help, description=description)
    if quiet:
        add_quiet(parser)
    add_options(parser, options)
    parser.set_defaults(func=func)
    return parser


def add_options(parser, options) -> None:
    """argparse arguments for options of rivercover_core.options, one argument group per option group."""
    from ..options import BOOL, FILES, FLOATS, POINTS

    groups = {}
    for o in options:
        target = parser if not o.group else groups.setdefault(o.group, parser.add_argument_group(o.group))
        text = (o.help + o.describe_default()).replace("%", "%%")  # argparse formats help with %
        if o.kind == BOOL:
            target.add_argument(*o.flags, dest=o.name, action="store_true", help=text)
            continue
        names = [o.name] if o.positional else list(o.flags)
        metavar = o.metavar or ("{" + ",".join(o.choices) + "}" if o.choices else None)
        kwargs = {"type": _argtype(o), "metavar": metavar, "help": text}
        if not o.positional:
            kwargs.update(dest=o.name, default=o.default, required=o.required)
        if o.kind in (FLOATS, FILES):
            kwargs["nargs"] = "+"
        if o.kind == POINTS:
            kwargs["action"] = "extend"
        target.add_argument(*names, **kwargs)


def _argtype(option):
    """One command-line word to a value (FLOATS: one number a word, `--water-values 1 2`)."""
    from ..options import FILE, FILES, FLOAT, FLOATS

    one = replace(option, kind=FLOAT) if option.kind == FLOATS else replace(option, kind=FILE) \
        if option.kind == FILES else option

    def parse(text: str):
        try:
            return one.parse(text)
        except ValueError as exc:
            raise argparse.ArgumentTypeError(str(exc)) from None
    return parse


def _glue_negative_points(argv: list[str]) -> list[str]:
    """Let `--upstream -80.66,33.77` work as `--upstream=-80.66,33.77` (argparse reads '-8...' as a flag)."""
    out, i = [], 0
    while i < len(argv):
        a = argv[i]
        following = argv[i + 1] if i + 1 < len(argv) else ""
        if a.startswith("--") and "=" not in a and following.startswith("-") and following[1:2].isdigit() \
                and not _NUMBER.match(following):
            out.append(f"{a}={argv[i + 1]}")
            i += 2
            continue
        out.append(a)
        i += 1
    return out


_NUMBER = re.compile(r"^-?\d+(\.\d*)?([eE][-+]?\d+)?$")  # argparse takes a plain negative number as a value


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # usage errors: one line, exit 2
        self.exit(2, f"{self.prog}: error: {message}\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="rivercover", description="Plan complete coverage surveys of rivers for an ASV.")
    from .. import __version__

    parser.add_argument("--version", action="version", version=f"rivercover {__version__}")
    parser.add_argument("--quiet", "-q", action="store_true", help="no progress output")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    for name in COMMAND_MODULES:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            if exc.name == name:
                continue
            raise
        module.register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    argv = _glue_negative_points(list(sys.argv[1:] if argv is None else argv))
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("default")
            result = args.func(args)
    except RiverCoverError as exc:
        print(f"rivercover: error: {exc}", file=sys.stderr)
        return exc.exit_code
    except BrokenPipeError:  # output piped into head and the like
        return 0
    except KeyboardInterrupt:
        print("rivercover: interrupted; nothing was written", file=sys.stderr)
        return 130
    return int(result or 0)


def print_json(obj) -> None:
    json.dump(obj, sys.stdout, indent=2, sort_keys=False)
    sys.stdout.write("\n")


if __name__ == "__main__":
    sys.exit(main())
