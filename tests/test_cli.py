import subprocess
import sys

import pytest
from helpers import ROOT, load_model

from quadlayer_cad.cli.main import EXIT_INTERNAL_ERROR, EXIT_OK, EXIT_USER_ERROR, main


def test_mesh_a_model_script(tmp_path, capsys):
    out, png = tmp_path / "tire.inp", tmp_path / "tire.png"
    code = main(["mesh", str(ROOT / "models" / "tire.py"), "--size", "6", "-o", str(out), "--plot", str(png)])
    assert code == EXIT_OK
    assert out.stat().st_size > 1000 and png.stat().st_size > 1000
    assert "min scaled Jacobian" in capsys.readouterr().out


def test_layers_option(tmp_path, capsys):
    assert main(["mesh", str(ROOT / "models" / "tire.py"), "--size", "6", "--layers", "3"]) == EXIT_OK
    assert "198 quads" in capsys.readouterr().out  # 3 x the 66 single-layer quads


def test_mesh_a_step_and_a_brep_file(tmp_path):
    import build123d as bd

    face = load_model("hat")["face"]
    bd.export_step(face, str(tmp_path / "hat.step"))
    bd.export_brep(face, str(tmp_path / "hat.brep"))
    for name in ("hat.step", "hat.brep"):
        assert main(["mesh", str(tmp_path / name), "--size", "1.5", "-o", str(tmp_path / f"{name}.inp")]) == EXIT_OK


@pytest.mark.parametrize(
    "script, message",
    [
        ("raise RuntimeError('boom')\n", "raised RuntimeError: boom"),
        ("x = 1\n", "defines neither `face` nor `model()`"),
    ],
)
def test_bad_scripts_are_user_errors(tmp_path, capsys, script, message):
    path = tmp_path / "bad.py"
    path.write_text(script)
    assert main(["mesh", str(path), "--size", "1"]) == EXIT_USER_ERROR
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err and len(err.strip().splitlines()) == 1


@pytest.mark.parametrize("content", ["", "not a step file\n"])
def test_unreadable_step_is_a_user_error(tmp_path, capsys, content):
    path = tmp_path / "broken.step"
    path.write_text(content)
    assert main(["mesh", str(path), "--size", "1"]) == EXIT_USER_ERROR
    assert "STEP" in capsys.readouterr().err


@pytest.mark.parametrize("size", ["0", "-2", "nan", "abc"])
def test_bad_size_is_a_user_error(capsys, size):
    assert main(["mesh", str(ROOT / "models" / "tire.py"), "--size", size]) == EXIT_USER_ERROR
    assert "--size" in capsys.readouterr().err


def test_missing_model_and_not_narrow_face(tmp_path, capsys):
    assert main(["mesh", str(tmp_path / "nothere.py"), "--size", "1"]) == EXIT_USER_ERROR
    square = tmp_path / "square.py"
    square.write_text("import build123d as bd\nface = bd.Face(bd.Wire.make_polygon([(0,0),(5,0),(5,5),(0,5)]))\n")
    assert main(["mesh", str(square), "--size", "1"]) == EXIT_USER_ERROR
    assert "not a narrow strip" in capsys.readouterr().err


def test_internal_error_exit_code(monkeypatch, capsys):
    from quadlayer_cad.cli import mesh as mesh_command

    def crash(*args, **kwargs):
        raise ZeroDivisionError("bug")

    monkeypatch.setattr(mesh_command, "mesh_face", crash)
    assert main(["mesh", str(ROOT / "models" / "tire.py"), "--size", "6"]) == EXIT_INTERNAL_ERROR
    assert "internal error" in capsys.readouterr().err


def test_console_script_runs(tmp_path):
    exe = ROOT / ".venv" / "bin" / "quadlayer"
    command = [str(exe)] if exe.exists() else [sys.executable, "-m", "quadlayer_cad.cli.main"]
    result = subprocess.run(command + ["mesh", str(ROOT / "models" / "wavy.py")], capture_output=True, text=True, cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert "quads" in result.stdout


@pytest.mark.parametrize("size", ["aspect:1.0", "curvature:0.25:1.5", "1.0"])
def test_size_kinds_on_the_command_line(capsys, size):
    assert main(["mesh", str(ROOT / "models" / "letter_m.py"), "--size", size]) == EXIT_OK
    assert "quads" in capsys.readouterr().out


def test_size_points_csv(tmp_path, capsys):
    csv = tmp_path / "sizes.csv"
    csv.write_text("x,y,length\n0,0,0.5\n90,0,3\n")
    out = tmp_path / "hat.inp"
    assert main(["mesh", str(ROOT / "models" / "hat.py"), "--size-points", str(csv), "-o", str(out)]) == EXIT_OK
    assert out.exists()
    bad = tmp_path / "bad.csv"
    bad.write_text("x,y\n1,2\n")
    assert main(["mesh", str(ROOT / "models" / "hat.py"), "--size-points", str(bad)]) == EXIT_USER_ERROR
    assert "x, y, length" in capsys.readouterr().err


@pytest.mark.parametrize("size", ["aspect:-1", "curvature:2:1", "curvature:1", "round:3"])
def test_bad_size_kinds_are_user_errors(capsys, size):
    assert main(["mesh", str(ROOT / "models" / "hat.py"), "--size", size]) == EXIT_USER_ERROR
    assert "--size" in capsys.readouterr().err


def test_width_threshold_options(capsys):
    args = ["mesh", str(ROOT / "models" / "widening.py"), "--size", "1", "--width-threshold", "1.2", "--max-layers", "6"]
    assert main(args) == EXIT_OK
    assert main(args[:-4] + ["--width-threshold", "-2"]) == EXIT_USER_ERROR
    assert "width_threshold must be a positive length" in capsys.readouterr().err


def test_bias_option(capsys):
    model = str(ROOT / "models" / "tire.py")
    assert main(["mesh", model, "--size", "6", "--layers", "4", "--bias", "1.5:both"]) == EXIT_OK
    assert main(["mesh", model, "--size", "6", "--layers", "4", "--bias", "0.2"]) == EXIT_USER_ERROR
    assert "bias must be a growth ratio" in capsys.readouterr().err


def test_version(capsys):
    import quadlayer_cad as ql

    with pytest.raises(SystemExit) as stopped:
        main(["--version"])
    assert stopped.value.code == 0 and ql.__version__ in capsys.readouterr().out


def test_an_unknown_output_format_is_refused_before_meshing(monkeypatch, capsys):
    from quadlayer_cad.cli import mesh as mesh_command

    def never(*args, **kwargs):
        raise AssertionError("meshed before the output name was checked")

    monkeypatch.setattr(mesh_command, "mesh_face", never)
    assert main(["mesh", str(ROOT / "models" / "tire.py"), "--size", "6", "-o", "tire.imp"]) == EXIT_USER_ERROR
    assert "unknown mesh format '.imp'" in capsys.readouterr().err
    assert main(["mesh", str(ROOT / "models" / "tire.py"), "--size", "6", "--plot", "tire.jpg"]) == EXIT_USER_ERROR
    assert ".png" in capsys.readouterr().err


@pytest.mark.parametrize("option", [["--width-threshold", "3"], ["--bias", "1.3"], ["--max-layers", "3"], ["--ends", "0", "2"]])
def test_a_stack_refuses_options_it_cannot_use(capsys, option):
    assert main(["mesh", str(ROOT / "models" / "laminate.py"), "--size", "2"] + option) == EXIT_USER_ERROR
    assert "stack of plies" in capsys.readouterr().err


def test_ends_on_the_command_line(capsys):
    model = str(ROOT / "models" / "hat.py")
    assert main(["mesh", model, "--size", "1.5", "--ends", "0", "10"]) == EXIT_OK
    assert main(["mesh", model, "--size", "1.5", "--ends", "0", "1"]) == EXIT_USER_ERROR
    assert "ends must be two edges that do not touch" in capsys.readouterr().err


def test_face_picks_one_of_several_in_a_step_file(tmp_path, capsys):
    import build123d as bd

    faces = [bd.Pos(0, 10 * i) * bd.Rectangle(30, 2) for i in range(2)]
    step = tmp_path / "two.step"
    bd.export_step(bd.Compound(faces), str(step))
    assert main(["mesh", str(step), "--size", "1"]) == EXIT_USER_ERROR
    assert "--face I" in capsys.readouterr().err
    assert main(["mesh", str(step), "--size", "1", "--face", "1"]) == EXIT_OK
    assert "30 quads" in capsys.readouterr().out
    assert main(["mesh", str(step), "--size", "1", "--face", "2"]) == EXIT_USER_ERROR
    assert "0 to 1" in capsys.readouterr().err
