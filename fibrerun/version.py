"""The package version and the model version that salts every scene hash."""

__version__ = "0.1.0"

MODEL_VERSION = "3"
"""Salt of every scene hash: bump it when a change alters the numbers a scene produces."""
