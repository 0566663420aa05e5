"""`cmake --install` puts the package where Debian's Python finds it: PREFIX/lib/python3.X/dist-packages,
on sys.path for the default prefix /usr/local (installed here into a temporary prefix)."""
import os
import subprocess
import sys

import pytest


def test_install_layout_is_importable(tmp_path):
    build = os.environ.get("CMPC_BUILD_DIR")
    if not build:
        pytest.skip("CMPC_BUILD_DIR is not set (ctest sets it)")
    r = subprocess.run(["cmake", "--install", build, "--prefix", str(tmp_path), "--component", "python"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    site = tmp_path / "lib" / f"python{sys.version_info.major}.{sys.version_info.minor}" / "dist-packages"
    assert (site / "cmpc" / "__init__.py").exists() and (site / "cmpc" / "env.py").exists()
    assert list((site / "cmpc").glob("_cmpc*.so"))
    # Debian's interpreter searches that folder under /usr/local (the default prefix)
    default_site = f"/usr/local/lib/python{sys.version_info.major}.{sys.version_info.minor}/dist-packages"
    assert default_site in sys.path or sys.prefix != "/usr"
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    r = subprocess.run([sys.executable, "-c", "import cmpc, cmpc.env; print(cmpc.__file__)"], cwd=tmp_path,
                       capture_output=True, text=True, env=env, timeout=60)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip().startswith(str(site))
