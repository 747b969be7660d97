"""`cmake --install` lays the package out in P/lib/python3/dist-packages, and the installed
package, imported from outside the build and source trees with LIPWALK_DATA_DIR unset, walks
with the installed data (P/share/lipwalk): breaking the installed scene makes it fail naming the
installed file, where the source tree's copy would have worked."""

import os
import subprocess

import pytest

PROGRAM = """
import os, lipwalk
print(os.path.dirname(lipwalk.__file__))
print(os.environ["LIPWALK_DATA_DIR"])
print(lipwalk.walk(None, overrides={"sim.duration_s": 0.05})["duration_s"] > 0)
"""


@pytest.fixture(scope="module")
def prefix(tmp_path_factory):
    build_dir = os.environ.get("LIPWALK_BUILD_DIR")
    cmake = os.environ.get("LIPWALK_CMAKE_COMMAND", "cmake")
    if not build_dir:
        pytest.skip("LIPWALK_BUILD_DIR is not set (run through ctest)")
    prefix = tmp_path_factory.mktemp("prefix")
    subprocess.run([cmake, "--install", build_dir, "--prefix", str(prefix)], check=True,
                   capture_output=True)
    return prefix


def run_installed(prefix, cwd):
    env = {k: v for k, v in os.environ.items() if k not in ("LIPWALK_DATA_DIR", "PYTHONPATH")}
    env["PYTHONPATH"] = str(prefix / "lib" / "python3" / "dist-packages")
    return subprocess.run(["/usr/bin/python3", "-c", PROGRAM], cwd=cwd, env=env,
                          capture_output=True, text=True)


def test_installed_package_uses_the_installed_data(prefix, tmp_path):
    package = prefix / "lib" / "python3" / "dist-packages" / "lipwalk"
    assert (package / "__init__.py").is_file() and (package / "sweeps.py").is_file()
    assert any(p.name.startswith("_lipwalk.") and p.suffix == ".so" for p in package.iterdir())
    result = run_installed(prefix, tmp_path)
    assert result.returncode == 0, result.stderr
    lines = result.stdout.split()
    assert lines == [str(package), str(prefix / "share" / "lipwalk"), "True"]
    scene = prefix / "share" / "lipwalk" / "models" / "scene.xml"
    scene.write_text("<mujoco><not-a-scene/></mujoco>")
    broken = run_installed(prefix, tmp_path)
    assert broken.returncode != 0
    assert str(scene) in broken.stderr
