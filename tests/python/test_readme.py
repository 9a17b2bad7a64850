# The README's Python example runs as it stands there (from a directory where data/models is the project's),
# under the validation layer.
import os
import re

import numpy as np

import vkmorph
from conftest import SOURCE_DIR


def test_the_readme_example_runs(tmp_path, monkeypatch):
    readme = (SOURCE_DIR / "README.md").read_text()
    found = re.search(r"<!-- readme-python-example -->\n```python\n(.*?)\n```\n<!-- /readme-python-example -->",
                      readme, re.S)
    assert found, "README.md: the Python example between the readme-python-example markers is missing"
    code = found.group(1)
    assert len(code.splitlines()) <= 10
    engines = []
    real = vkmorph.Engine

    def validating(*args, **kwargs):
        engines.append(real(*args, validation=True, **kwargs))
        return engines[-1]

    (tmp_path / "data").symlink_to(SOURCE_DIR / "data")
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(vkmorph, "Engine", validating)
    namespace = {}
    exec(compile(code, "README.md", "exec"), namespace)
    assert engines and all(e.validationMessages() == 0 for e in engines)
    pngs = [p for p in tmp_path.iterdir() if p.suffix == ".png"]
    assert pngs, "the example writes a PNG"
    frames = [v for v in namespace.values() if isinstance(v, np.ndarray) and v.ndim == 3]
    assert frames and frames[0].shape[2] == 4
