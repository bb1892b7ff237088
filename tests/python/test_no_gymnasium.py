"""The envs where Gymnasium is not installed: the same classes over autotelic.spaces and plain base classes.
Each test runs a fresh interpreter in which `import gymnasium` fails, whatever this one has."""

import os
import subprocess
import sys
import textwrap

HIDE = "import sys\nsys.modules['gymnasium'] = None  # import gymnasium now raises ImportError\n"


def _run(code, root):
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(p for p in sys.path if p)
    done = subprocess.run([sys.executable, "-c", HIDE + textwrap.dedent(code)], cwd=root, env=env,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr


def test_without_gymnasium_the_envs_use_autotelics_spaces_and_plain_bases(root):
    _run("""
        import numpy as np
        import autotelic
        from autotelic import env as env_module, spaces, vector_env
        assert env_module._gym is None and vector_env._gym is None
        assert autotelic.ArenaEnv.__mro__[1] is object and autotelic.VectorArenaEnv.__mro__[1] is object
        env = autotelic.ArenaEnv(reward="prediction-error")
        assert isinstance(env.observation_space, spaces.Box) and isinstance(env.action_space, spaces.Discrete)
        obs, info = env.reset(seed=3)
        assert env.observation_space.contains(obs)
        first = [env.step(k % 9)[1] for k in range(40)]
        env.reset(seed=3)
        assert [env.step(k % 9)[1] for k in range(40)] == first  # a seeded reset restarts the module
        venv = autotelic.VectorArenaEnv(2, reward="score", threads=1)
        assert venv.metadata["autoreset_mode"] == "next_step"
        assert isinstance(venv.single_action_space, spaces.Discrete)
        assert isinstance(venv.action_space, spaces.MultiDiscrete)
        obs, infos = venv.reset(seed=1)
        assert obs.shape == (2, 10, 40)
        venv.step(venv.action_space.sample())
    """, root)


def test_without_gymnasium_sonar_is_a_dict_and_the_mobile_robot_multidiscrete(root, configs):
    _run(f"""
        import autotelic
        from autotelic import spaces
        sonar = autotelic.ArenaEnv(autotelic.load_config({str(configs / "sonar.toml")!r}),
                                   reward="prediction-error")
        assert isinstance(sonar.observation_space, spaces.Dict)
        assert list(sonar.observation_space.keys()) == ["camera", "sonar"]
        obs, _ = sonar.reset(seed=2)
        assert sonar.observation_space.contains(obs)
        mobile = autotelic.ArenaEnv(autotelic.load_config({str(configs / "homeostasis.toml")!r}),
                                    reward="drives")
        assert isinstance(mobile.action_space, spaces.MultiDiscrete)
        mobile.reset(seed=2)
        mobile.step(mobile.action_space.sample())
    """, root)
