"""Scenarios from Python: the same strict loader as the CLI, refusals carrying file, line, key."""
import copy

import pytest
import yaml_free_fixture as fx

import trackcover as tc


def test_load_scenario_reads_table_one(fig5):
    assert fig5.name == "paper_fig5"
    assert fig5.num_sensors == 20
    assert fig5.num_steps == 500
    assert fig5.times.shape == (501,)
    assert fig5.fov_radii.tolist() == [5.0] * 20
    assert fig5.region == {"x_min": 0.0, "x_max": 600.0, "y_min": -150.0, "y_max": 300.0}


def test_scenario_from_dict_matches_the_file(fig5):
    s = tc.scenario_from_dict(fx.small_scenario())
    assert s.num_sensors == 3 and s.num_steps == 100 and s.planner == "grid"


def test_a_bad_key_in_a_file_names_file_line_and_key(tmp_path, source):
    text = (source / "scenarios" / "paper_fig5.yaml").read_text()
    bad = text.replace("time_step: 0.1", "time_step: -0.1", 1)
    assert bad != text
    path = tmp_path / "bad.yaml"
    path.write_text(bad)
    with pytest.raises(tc.ScenarioError) as info:
        tc.load_scenario(str(path))
    e = info.value
    assert e.file == str(path)
    assert e.key == "time_step"
    assert bad.splitlines()[e.line - 1].lstrip().startswith("time_step:")
    assert isinstance(e, ValueError)


def test_a_bad_dict_names_the_key_path():
    d = fx.small_scenario()
    d["target"]["intervals"][1]["start"] = 12
    with pytest.raises(tc.ScenarioError) as info:
        tc.scenario_from_dict(d)
    assert info.value.key == "target.intervals[1].start"
    unknown = copy.deepcopy(fx.small_scenario())
    unknown["sensors"][0]["fov_radus"] = 5
    with pytest.raises(tc.ScenarioError) as info:
        tc.scenario_from_dict(unknown)
    assert "fov_radus" in info.value.key


def test_a_missing_file_is_refused():
    with pytest.raises(tc.ScenarioError):
        tc.load_scenario("/nonexistent/scenario.yaml")
