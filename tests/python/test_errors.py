"""Config errors raise hdisim.ConfigError with the CLI's message, file, line and key."""
import os

import pytest

from conftest import CONFIG, SOURCE, cli


def bad_config(tmp_path):
    """femto_mtp.toml with [dynamics] dt_s negative, its files found from tmp_path;
    returns (path, the line of dt_s)."""
    configs = os.path.join(SOURCE, "configs")
    lines = open(CONFIG).read().split("\n")
    line = next(k for k, l in enumerate(lines) if l.startswith("dt_s = ")) + 1
    lines[line - 1] = "dt_s = -2.5e-8"
    text = "\n".join(lines).replace('abs = "abs/', f'abs = "{configs}/abs/').replace('file = "disk/', f'file = "{configs}/disk/')
    path = tmp_path / "bad.toml"
    path.write_text(text)
    return path, line


def test_config_error_names_the_line_as_the_cli(hdisim_module, tmp_path):
    path, line = bad_config(tmp_path)
    with pytest.raises(hdisim_module.ConfigError) as info:
        hdisim_module.load(path)
    e = info.value
    assert e.line == line and e.column > 0
    assert e.key == "dynamics.dt_s"
    assert os.path.basename(e.file) == "bad.toml"
    assert str(e) == e.message and e.message.startswith(f"{e.file}:{line}:{e.column}: error: ")
    printed = cli("check", str(path), check=False)
    assert printed.returncode != 0
    assert printed.stderr.split("\n")[0] == e.message.split("\n")[0]


def test_override_error_has_no_line(hdisim_module):
    with pytest.raises(hdisim_module.ConfigError) as info:
        hdisim_module.load(CONFIG, set={"grid.nx": "many"})
    assert info.value.line == 0 and info.value.key == "grid.nx"
    assert "grid.nx" in str(info.value)
    with pytest.raises(hdisim_module.ConfigError) as info:
        hdisim_module.load(CONFIG, set={"grid.nxx": 33})
    assert info.value.key == "grid.nxx" and "nx" in str(info.value)  # did you mean


def test_unsupported_override_value_is_a_type_error(hdisim_module):
    with pytest.raises(TypeError, match=r"set\[grid.nx\]"):
        hdisim_module.load(CONFIG, set={"grid.nx": object()})


def test_failed_solve_raises_run_failure(hdisim_module):
    # Without a contact model the slider may not touch the disk.
    case = hdisim_module.load(CONFIG, set={"grid.nx": 33, "grid.ny": 33, "contact.model": "none"})
    with pytest.raises(hdisim_module.RunFailure) as info:
        case.pressure(fh_m=-5e-9)
    assert info.value.cause == "physically_invalid"
    assert "in the disk" in str(info.value) and info.value.diagnostics["fh_min_m"] < 0


def test_run_into_an_output_dir_that_is_a_file_is_a_value_error(hdisim_module, tmp_path):
    # The CLI's words for the file in the way, before any solve, and nothing written.
    taken = tmp_path / "taken"
    taken.write_text("a file\n")
    case = hdisim_module.load(CONFIG, set={"grid.nx": 33, "grid.ny": 33, "output.plots": False})
    with pytest.raises(ValueError) as info:
        case.run(t_end_s=2.5e-7, output_dir=str(taken / "run"))
    assert str(info.value) == (f"output_dir: '{taken / 'run'}': its parent '{taken}' is a regular file; "
                               "expected a folder for the results (it is created when missing)")
    assert taken.read_text() == "a file\n"
