# The Python module's tests: every GPU test runs on the default Vulkan device (VKMORPH_DEVICE chooses another, as
# for the C++ tests) under VK_LAYER_KHRONOS_validation, and fails on any validation message.
import os
import pathlib
import subprocess

import pytest

import vkmorph

SOURCE_DIR = pathlib.Path(os.environ.get("VKMORPH_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
MODELS = SOURCE_DIR / "data" / "models"
CLI = os.environ.get("VKMORPH_CLI", str(SOURCE_DIR / "build" / "vkmorph"))

_engines = []


def validated_engine():
    """An Engine under the validation layer whose messages fail the test that made it (and every later one)."""
    engine = vkmorph.Engine(validation=True, device=os.environ.get("VKMORPH_DEVICE", ""))
    _engines.append(engine)
    return engine


@pytest.fixture(scope="session")
def engine():
    # One for the process: instance and device creation under the validation layer is slow.
    return validated_engine()


@pytest.fixture(autouse=True)
def no_validation_messages():
    before = [e.validationMessages() for e in _engines]
    yield
    for i, e in enumerate(_engines):
        start = before[i] if i < len(before) else 0
        assert e.validationMessages() == start, "validation messages (printed above on stderr)"


def run_cli(*args, **kwargs):
    """The vkmorph tool under the validation layer; its stdout as bytes."""
    env = dict(os.environ, VKMORPH_VALIDATE="1")
    return subprocess.run([CLI, *args], check=True, stdout=subprocess.PIPE, env=env, **kwargs).stdout
