"""snookie.World from Python: loading with overrides, the resolved YAML, and InputError."""

import re

import pytest

import snookie


def test_load_applies_overrides_in_order(worlds):
    w = snookie.World.load(
        str(worlds / "fig9_wall45.yaml"),
        overrides={"simulation.duration": 2.5, "mission.speed": 0.2,
                   "start.position": [0.0, 0.1, -2.0], "mission.avoidance.criterion": "norm"},
    )
    assert w.duration == 2.5
    text = w.resolved_yaml()
    assert re.search(r"^  speed: 0\.2000000000", text, re.M), text
    assert "criterion: norm" in text
    # The resolved YAML loads back to the same world.
    again = snookie.World.from_yaml(text, name="resolved", base_dir=str(worlds))
    assert again.resolved_yaml() == text
    assert w.vehicle.sensors == again.vehicle.sensors
    assert len(w.vehicle.thrusters) == 6


def test_world_built_in_code():
    w = snookie.World().add_wall("front", [1.0, 0.0, 0.0], [-1.0, 0.0, 0.0])
    w.add_sphere("ball", [0.0, 2.0, 0.0], 0.3)
    assert w.obstacle_names == ["front", "ball"]


def corpus_annotations(path):
    """The `# key:`, `# line:` and `# column:` comments heading a malformed corpus file."""
    notes = {}
    for line in path.read_text().splitlines():
        m = re.match(r"# (key|line|column): (.*)$", line)
        if m:
            notes[m.group(1)] = m.group(2).strip()
    return notes


@pytest.mark.parametrize("name", ["unknown_detector", "unknown_steering", "negative_radius",
                                  "nan_number", "mission_unknown_key"])
def test_a_malformed_world_raises_input_error_with_its_location(test_data, name):
    path = test_data / "malformed" / f"{name}.yaml"
    notes = corpus_annotations(path)
    with pytest.raises(snookie.InputError) as caught:
        snookie.World.load(str(path))
    e = caught.value
    assert isinstance(e, ValueError)
    assert e.file == str(path)
    assert e.key == notes["key"]
    assert e.line == int(notes["line"])
    assert e.column == int(notes["column"]) if "column" in notes else e.column > 0
    assert e.message and e.message in str(e)


def test_a_bad_override_names_itself(worlds):
    with pytest.raises(snookie.InputError) as caught:
        snookie.World.load(str(worlds / "fig9_wall45.yaml"), overrides={"mission.speed": "abc"})
    assert caught.value.key == "mission.speed"
    assert caught.value.file == "<override mission.speed=abc>"


def test_an_override_of_no_yaml_type_is_a_type_error(worlds):
    with pytest.raises(TypeError):
        snookie.World.load(str(worlds / "fig9_wall45.yaml"), overrides={"mission.speed": {}})


def test_a_missing_file_raises_input_error(tmp_path):
    with pytest.raises(snookie.InputError) as caught:
        snookie.World.load(str(tmp_path / "nothing.yaml"))
    assert caught.value.file == str(tmp_path / "nothing.yaml")
