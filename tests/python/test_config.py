"""autotelic.load_config, Config and keys(): the command line's config code, its errors as ValueError."""

import tomllib

import pytest

import autotelic


def test_defaults_without_a_path():
    cfg = autotelic.load_config()
    assert cfg["run.seed"] == 1
    assert cfg["learning.eta_predict"] == pytest.approx(0.1)


def test_a_file_with_overrides_seed_and_trials(configs):
    cfg = autotelic.load_config(configs / "paper-internal.toml", set={"learning.eta_predict": 0.25}, seed=3,
                                trials=7)
    assert (cfg["run.seed"], cfg["run.trials"]) == (3, 7)
    assert cfg["learning.eta_predict"] == pytest.approx(0.25)


def test_overrides_as_key_value_strings():
    cfg = autotelic.load_config(set=["run.controller=\"handcoded\"", "run.trials=4"])
    assert cfg["run.controller"] == "handcoded"
    assert cfg["run.trials"] == 4


def test_keys_are_every_key_of_the_command_line():
    names = [k["name"] for k in autotelic.keys()]
    assert "learning.eta_predict" in names
    cfg = autotelic.load_config()
    for name in names:
        assert name in cfg, name
    assert cfg["decoy.speed_mps"] == cfg["body.decoy.speed_mps"] == pytest.approx(0.27)


def test_every_numeric_key_has_a_range_and_a_doc():
    for k in autotelic.keys():
        assert k["doc"], k["name"]
        if k["type"] in ("number", "integer"):
            lo, hi, _, _ = k["range"]
            assert lo <= hi, k["name"]


def test_to_toml_reads_back_to_the_same_config():
    cfg = autotelic.load_config(seed=9, set={"learning.eta_reward": 0.4})
    again = autotelic.Config(autotelic._core.load_config_text(cfg.to_toml(), "x", []))
    assert again.to_toml() == cfg.to_toml()


def test_a_string_with_a_quote_a_backslash_and_a_newline_is_set_and_read_back_unchanged():
    path = 'runs/a "b" \\ c\nd\te/network.bin'
    cfg = autotelic.load_config(set={"run.init_network": path})
    assert cfg["run.init_network"] == path
    again = autotelic.Config(autotelic._core.load_config_text(cfg.to_toml(), "x", []))
    assert again["run.init_network"] == path


def test_toml_string_is_the_config_writers_escape():
    assert autotelic._core.toml_string('a"b\\c\n\x01') == '"a\\"b\\\\c\\n\\u0001"'


def test_every_key_and_value_matches_the_config_toml():
    cfg = autotelic.load_config(set={"senses": ["camera", "sonar"], "signal.mix.rnd": 0.5})
    # config.toml read by Python's own TOML reader, its tables flattened to dotted keys ([[body]] by name).
    doc = tomllib.loads(cfg.to_toml())
    flat = {}
    for key, value in doc.items():
        if key == "body":
            for body in value:
                flat.update({f"body.{body['name']}.{k}": v for k, v in body.items() if k != "name"})
        elif isinstance(value, dict):
            stack = [(key, value)]
            while stack:
                prefix, table = stack.pop()
                for k, v in table.items():
                    if isinstance(v, dict):
                        stack.append((f"{prefix}.{k}", v))
                    else:
                        flat[f"{prefix}.{k}"] = v
        else:
            flat[key] = value
    assert sorted(flat) == sorted(cfg.keys()) and len(flat) > 100
    assert {k: cfg[k] for k in flat} == flat
    assert cfg["senses"] == ["camera", "sonar"] and cfg["signal.mix.rnd"] == 0.5
    assert cfg["body.decoy.shape"] == "pioneer" and cfg["decoy.gray"] == cfg["body.decoy.gray"]


def test_an_unknown_key_raises_value_error_naming_it():
    with pytest.raises(ValueError, match="learning.no_such_key"):
        autotelic.load_config(set={"learning.no_such_key": 1})


def test_a_value_out_of_range_raises_value_error_naming_the_key():
    with pytest.raises(ValueError, match="learning.eta_predict"):
        autotelic.load_config(set={"learning.eta_predict": -1.0})


def test_a_wrong_type_raises_value_error_naming_the_key():
    with pytest.raises(ValueError, match="run.trials"):
        autotelic.load_config(set={"run.trials": "many"})


def test_a_missing_file_raises_value_error_naming_it(tmp_path):
    with pytest.raises(ValueError, match="nope.toml"):
        autotelic.load_config(tmp_path / "nope.toml")


def test_a_malformed_file_raises_value_error(root):
    with pytest.raises(ValueError, match="malformed.toml"):
        autotelic.load_config(root / "tests" / "data" / "malformed.toml")


def test_a_value_python_cannot_write_as_toml_raises_value_error():
    with pytest.raises(ValueError, match="run.seed"):
        autotelic.load_config(set={"run.seed": [1, 2]})


def test_an_unknown_key_read_raises_key_error():
    with pytest.raises(KeyError, match="no.such"):
        autotelic.load_config()["no.such"]


def test_every_damaged_config_of_the_test_data_loads_or_raises_value_error(root):
    for path in sorted((root / "tests" / "data").glob("*.toml")):
        try:
            autotelic.load_config(path)
        except ValueError as e:
            assert path.name in str(e), (path, e)
