"""The installed version of vc_traci (the package metadata's, from pyproject.toml)."""

from importlib import metadata as _metadata

try:
    __version__ = _metadata.version("vc_traci")
except _metadata.PackageNotFoundError:  # a source tree that is not installed
    __version__ = "0.0.0+unknown"
