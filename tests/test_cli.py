"""The command line as a user first meets it: every command's --help."""
import pytest

from conftest import run_cli

COMMANDS = ["synth", "watermask", "channel", "plan", "simulate", "export", "upload", "importlog", "report", "depth",
            "resume"]
QUIET_ALWAYS = {"synth", "simulate"}  # they print only their result


@pytest.mark.parametrize("command", COMMANDS)
def test_every_command_explains_itself(command):
    code, out, err = run_cli(command, "--help")
    assert code == 0 and err == "", err
    assert out.startswith(f"usage: rivercover {command}")
    assert ("--quiet" in out) == (command not in QUIET_ALWAYS)


def test_plan_help_shows_the_defaults_with_their_units():
    code, out, _ = run_cli("plan", "--help")
    assert code == 0
    flat = " ".join(out.split())
    assert "(default 10 %)" in flat and "(default 655)" in flat
