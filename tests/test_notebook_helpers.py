"""The notebooks' helper (``common.notebook.results_dir``): run cold, a notebook stops with one line naming
the command that writes what it reads; outside a checkout, with one line saying so."""

import pytest

from common.notebook import results_dir


def test_a_cold_checkout_names_the_command_that_writes_the_results(tmp_path, monkeypatch):
    (tmp_path / "Snakefile").write_text("")
    monkeypatch.chdir(tmp_path)
    message = r"results/p3_dc_motor/data is missing: run `snakemake p3_all` first"
    with pytest.raises(FileNotFoundError, match=message):
        results_dir("p3_dc_motor")
    (tmp_path / "results" / "p3_dc_motor" / "data").mkdir(parents=True)
    assert results_dir("p3_dc_motor") == tmp_path / "results" / "p3_dc_motor"


def test_outside_a_checkout_the_error_says_so(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(RuntimeError, match="inside the repository checkout"):
        results_dir("p1_kmpc")
