"""Shared fixtures of the Python module's tests: the package on the path, the vislab binary (its command-line twin)
and the references (numpy, nibabel, the MRI head of mricron-data), installed from Debian when missing."""
import os
import subprocess
import sys

import pytest

BUILD = os.environ.get("VISLAB_BUILD", os.path.join(os.path.dirname(__file__), "..", "..", "build"))
sys.path.insert(0, os.path.join(BUILD, "python"))


def ensure(module, package):
    """Imports module, installing the Debian package that ships it when it is missing."""
    try:
        return __import__(module)
    except ImportError:
        subprocess.run(["apt-get", "install", "-y", "-qq", package], check=True, stdout=subprocess.DEVNULL)
        return __import__(module)


@pytest.fixture(scope="session")
def binary():
    """Runs `vislab ARGS...`; returns the completed process (check=True)."""
    exe = os.environ.get("VISLAB_BIN", os.path.join(BUILD, "bin", "vislab"))

    def run(*args, check=True):
        return subprocess.run([exe, *map(str, args)], check=check, capture_output=True, text=True)
    return run


def ensure_file(path, package):
    """path, installing the Debian package that ships it when it is missing (a fresh machine has no reference data)."""
    if not os.path.exists(path):
        subprocess.run(["apt-get", "install", "-y", "-qq", package], check=True, stdout=subprocess.DEVNULL)
    return path


MRI_HEAD = ensure_file("/usr/share/mricron/templates/ch2.nii.gz", "mricron-data")
NIBABEL_DATA = "/usr/lib/python3/dist-packages/nibabel/tests/data"
