"""The CLI's model options (--contact, --law, --alpha, --lam, --k, --boundary, --kd), shared by simulate, compare
and reproduce: they reach the canonical input, and a bad value names its gain."""

import json

import pytest

from pathogait import cli


def test_model_options_reach_the_canonical_input(capsys):
    assert cli.main(["simulate", "--json", "--steps", "3", "--contact", "unilateral", "--law", "computed_torque",
                     "--alpha", "12", "--lam", "20", "21", "22", "23", "--k", "30", "--boundary", "0.2",
                     "--kd", "5"]) == 0
    model = json.loads(capsys.readouterr().out)["input"]["model"]
    assert model == {"contact": "unilateral", "controller": {"law": "computed_torque", "alpha": [12.0] * 5,
                                                             "lam": [20.0, 21.0, 22.0, 23.0], "k": 30.0,
                                                             "boundary": 0.2, "kd": 5.0}}


def test_the_text_output_says_what_the_ground_did(capsys):
    assert cli.main(["simulate", "--steps", "3"]) == 0
    assert "contact (pinned): smallest normal reaction" in capsys.readouterr().out


@pytest.mark.parametrize("argv, field", [(["--lam", "1", "2"], "gains.lam"), (["--alpha", "0"], "gains.alpha"),
                                         (["--k", "-1"], "gains.k"), (["--kd", "1000"], "gains.kd")])
def test_a_bad_gain_is_an_error_naming_it(capsys, argv, field):
    assert cli.main(["simulate", "--steps", "1", *argv]) == 2
    assert field in capsys.readouterr().err


@pytest.mark.parametrize("command", ["simulate", "compare", "reproduce"])
def test_every_simulating_command_takes_the_same_model_options(command):
    parser_args = cli.build_parser().parse_args([command, "--out", "x"] if command == "reproduce" else [command])
    assert {"contact", "law", "alpha", "lam", "k", "boundary", "kd"} <= set(vars(parser_args))
