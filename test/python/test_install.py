"""cmake --install puts the module into the prefix's Python site directory, and it imports from
there with PYTHONPATH alone, loading the installed libpcl_frontier through its RPATH."""

import os
import subprocess
import sys

import pytest


def test_the_installed_module_imports_from_the_prefix(tmp_path):
    build = os.environ.get("PCL_FRONTIER_BUILD_DIR")
    if not build:
        pytest.skip("PCL_FRONTIER_BUILD_DIR is not set (ctest sets it)")
    prefix = tmp_path / "prefix"
    subprocess.run([os.environ["CMAKE_COMMAND"], "--install", build, "--prefix", str(prefix)],
                   check=True, capture_output=True)
    site = prefix / os.environ["PCL_FRONTIER_PYTHON_INSTALL_DIR"]
    environment = {k: v for k, v in os.environ.items() if k != "LD_LIBRARY_PATH"}
    environment["PYTHONPATH"] = str(site)
    program = (
        "import numpy, pcl_frontier\n"
        "print(pcl_frontier.__file__)\n"
        "indices, scores = pcl_frontier.detect(numpy.eye(3))\n"
        "print([line.split()[-1] for line in open('/proc/self/maps')\n"
        "       if 'libpcl_frontier.so' in line][0])\n"
    )
    result = subprocess.run([sys.executable, "-c", program], env=environment, cwd=tmp_path,
                            check=True, capture_output=True, text=True)
    module, library = result.stdout.split()
    assert os.path.dirname(module) == str(site)
    assert os.path.realpath(library).startswith(os.path.realpath(prefix))
