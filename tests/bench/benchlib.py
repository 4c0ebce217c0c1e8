"""Shared helpers of the side-by-side benchmark scripts."""
import subprocess


def ensure(module, package):
    """Imports module, installing the Debian package that ships it when it is missing."""
    try:
        __import__(module)
    except ImportError:
        subprocess.run(["apt-get", "install", "-y", "-qq", package], check=True)
