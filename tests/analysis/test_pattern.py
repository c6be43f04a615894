"""analysis.pattern.snapshot_potential: the potential a disk dataset records, and no silent
fallback to the thesis's where it records none."""
import pytest
import xarray as xr
import yaml

from galsph.analysis.pattern import snapshot_potential
from galsph.errors import InputError
from galsph.potentials import GalacticPotential


def dataset(**attrs):
    return xr.Dataset(attrs=attrs)


def test_the_recorded_potential_is_rebuilt():
    two_arms = GalacticPotential(n_arms=2, pitch_angle=20.0).parameters()
    settled = dataset(potential=yaml.safe_dump(two_arms))  # as galsph settle/ics write it
    snap = dataset(config=yaml.safe_dump({"experiment": "disk", "potential": two_arms}))
    recorded = dataset(potential=yaml.safe_dump(two_arms), potential_class="GalacticPotential")
    for ds in (settled, snap, recorded):
        assert snapshot_potential(ds).parameters() == two_arms
    # an empty mapping is the thesis's potential, said explicitly
    thesis = GalacticPotential().parameters()
    assert snapshot_potential(dataset(potential="{}")).parameters() == thesis
    assert snapshot_potential(dataset(config="potential: {}\n")).parameters() == thesis
    off = snapshot_potential(dataset(config=yaml.safe_dump({"potential": {"spiral": False}})))
    assert off.spiral is None and off.disk is not None


@pytest.mark.parametrize("attrs,match", [
    ({}, "does not record the potential"),
    ({"potential": ""}, "does not record the potential"),
    ({"config": "experiment: disk\n"}, "does not record the potential"),
    ({"config": "[unclosed"}, "`config` attribute is not YAML"),
    ({"potential": "- 1\n- 2\n"}, "`potential` attribute is not a YAML mapping"),
    ({"config": "potential: 3\n"}, "`potential` of its `config` is not a mapping"),
    ({"potential": "n_arms: 0\n"}, "its potential: n_arms"),
    ({"potential": "{}", "potential_class": "SinusoidalPotential"},
     "made in a SinusoidalPotential, not the galactic potential"),
    ({"potential": "{}", "potential_class": "none"}, "made in no potential"),
])
def test_a_dataset_without_a_usable_potential_is_refused(attrs, match):
    with pytest.raises(InputError, match=match) as err:
        snapshot_potential(dataset(**attrs), "--snapshot f.nc")
    assert str(err.value).startswith("--snapshot f.nc: ")
