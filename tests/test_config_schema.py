"""The config schema (workflow/schemas/config.schema.yaml) refuses bad values before any job runs.

Most cases go through `snakemake.utils.validate` in this process, on config/config.yaml with an
override merged over it the way Snakemake merges a `--configfile` (fast); a few go through a real
`snakemake -n` in a temporary work folder to show that the workflow stops before planning any job,
naming the key.
"""
import copy

import pytest
import yaml
from snakemake.exceptions import WorkflowError
from snakemake.utils import update_config, validate

from snakemake_runs import REPO, snakemake

SCHEMA = REPO / "workflow" / "schemas" / "config.schema.yaml"
DEFAULT = yaml.safe_load((REPO / "config" / "config.yaml").read_text())


def _check(override):
    """None if the default config with `override` (YAML text) merged over it validates, else
    the validation message."""
    config = copy.deepcopy(DEFAULT)
    update_config(config, yaml.safe_load(override))
    try:
        validate(config, str(SCHEMA))
    except WorkflowError as err:
        return str(err)
    return None


@pytest.mark.parametrize("name", ["config", "smoke", "thesis"])
def test_the_shipped_configs_validate(name):
    assert _check((REPO / "config" / f"{name}.yaml").read_text()) is None


# (override, the key the message must name as `instance[...]`, a word of the reason)
BAD = [
    ("{settle: {dt: 0}}", "['settle']['dt']", "minimum"),
    ("{settle: {dt: -1.0}}", "['settle']['dt']", "minimum"),
    ("{settle: {dt: .nan}}", "['settle']['dt']", "nan"),
    ("{settle: {dt: .inf}}", "['settle']['dt']", "inf"),
    ("{settle: {dt: one}}", "['settle']['dt']", "not of type"),
    ("{settle: {t_settle: .nan}}", "['settle']['t_settle']", "nan"),
    ("{settle: {t_settle: -5}}", "['settle']['t_settle']", "minimum"),
    ("{settle: {threads: 0}}", "['settle']['threads']", "minimum"),
    ("{settle: {threads: 1.5}}", "['settle']['threads']", "not of type"),
    ("{settle: {fig4_2_n: -100}}", "['settle']['fig4_2_n']", "minimum"),
    ("{disk: {threads: 0}}", "['disk']['threads']", "minimum"),
    ("{disk: {runs: [{name: a, ics: T50, temperature: -50, t_end: 10, snapshot_every: 5}]}}",
     "['disk']['runs'][0]['temperature']", "minimum"),
    ("{disk: {runs: [{name: a, ics: T50, temperature: 0, t_end: 10, snapshot_every: 5}]}}",
     "['disk']['runs'][0]['temperature']", "minimum"),
    ("{disk: {runs: [{name: a, ics: T50, temperature: .inf, t_end: 10, snapshot_every: 5}]}}",
     "['disk']['runs'][0]['temperature']", "inf"),
    ("{disk: {runs: [{name: a, ics: T50, temperature: 50, t_end: 0, snapshot_every: 5}]}}",
     "['disk']['runs'][0]['t_end']", "minimum"),
    ("{disk: {runs: [{name: a, ics: T50, temperature: 50, t_end: .nan, snapshot_every: 5}]}}",
     "['disk']['runs'][0]['t_end']", "nan"),
    ("{disk: {runs: [{name: a, ics: T50, temperature: 50, t_end: 10, snapshot_every: 5, "
     "sph: {beta: -1}}]}}", "['disk']['runs'][0]['sph']['beta']", "minimum"),
    ("{disk: {runs: [{name: a, ics: T50, temperature: 50, t_end: 10, snapshot_every: 5, "
     "sph: {gamma: 2}}]}}", "'gamma' was unexpected", "Additional properties"),
    ("{ics: {sets: [{name: a, n: 0, temperature: 50}]}}", "['ics']['sets'][0]['n']", "minimum"),
    ("{ics: {sets: [{name: a, n: many, temperature: 50}]}}", "['ics']['sets'][0]['n']",
     "not of type"),
    ("{ics: {sets: [{name: a, n: 1000, temperature: 50, n_arms: 100}]}}",
     "['ics']['sets'][0]['n_arms']", "maximum"),
    ("{ics: {dispersion: 2.0}}", "['ics']['dispersion']", "maximum"),
    ("{h2: {model: {recombination_efficiency: 3.0}}}",
     "['h2']['model']['recombination_efficiency']", "maximum"),
    ("{h2: {parcel: {step: -0.001}}}", "['h2']['parcel']['step']", "minimum"),
    ("{chapter3: {n: 10}}", "['chapter3']['n']", "minimum"),
    ("{chapter3: {dispersion: {los_step: 400}}}", "['chapter3']['dispersion']['los_step']",
     "maximum"),
    ("{chapter3: {dispersion: {selections: [dense]}}}",
     "['chapter3']['dispersion']['selections']", "contain"),
    ("{chapter3: {dispersion: {selections: [energy, mass]}}}",
     "['chapter3']['dispersion']['selections'][1]", "is not one of"),
    ("{clumps: {section: [.nan, 1.0, 2.0, 3.0]}}", "['clumps']['section'][0]", "nan"),
    ("{clumps: {cell_pc: -.inf}}", "['clumps']['cell_pc']", "minimum"),
    ("{chapter4: {fig4_18_extent: [-.inf, 1.0, 2.0, 3.0]}}", "['chapter4']['fig4_18_extent'][0]",
     "inf"),
    ("{settle: {no_such_key: 1}}", "'no_such_key' was unexpected", "Additional properties"),
    ("{no_such_section: {a: 1}}", "'no_such_section' was unexpected", "Additional properties"),
]


@pytest.mark.parametrize("override, key, reason", BAD, ids=[case[0] for case in BAD])
def test_the_schema_refuses_a_bad_value_naming_its_key(override, key, reason):
    message = _check(override)
    assert message is not None, f"{override} was accepted"
    assert key in message and reason in message, message


# a few through Snakemake itself: it stops before planning any job, naming the key
DRY_RUNS = [
    ("disk:\n  threads: 0\n", "['disk']['threads']"),
    ("settle:\n  dt: .nan\n", "['settle']['dt']"),
    ("chapter3:\n  n: lots\n", "['chapter3']['n']"),
]


@pytest.mark.parametrize("text, key", DRY_RUNS, ids=[case[1] for case in DRY_RUNS])
def test_a_dry_run_stops_on_a_bad_value_before_any_job(tmp_path, text, key):
    configfile = tmp_path / "bad.yaml"
    configfile.write_text(text)
    result = snakemake(tmp_path / "work", configfile, "-n", timeout=120)
    out = result.stdout + result.stderr
    assert result.returncode != 0, out
    assert key in out, out
    assert "Job stats" not in out and "rule " not in result.stdout, out
