"""The `eli` command lists its subcommands and says plainly when asked for one it lacks."""

from eli_kg import cli


def test_help_lists_every_subcommand(capsys):
    assert cli.main(["--help"]) == 0
    out = capsys.readouterr().out
    for name in cli.COMMANDS:
        assert name in out


def test_unknown_command_is_refused_with_status_2(capsys):
    assert cli.main(["fly"]) == 2
    assert "unknown command" in capsys.readouterr().err
