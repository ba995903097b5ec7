"""Errors a user can cause, each rendered as one line by the CLI.

Every error names *where* (a file, a config field) and *what was expected*, so
that the message alone tells the user what to fix.
"""

from __future__ import annotations

from pathlib import Path


class UetaError(Exception):
    """Base class of every error the package raises on purpose."""


class ConfigError(UetaError):
    """A configuration value is missing, of the wrong type or out of range."""

    def __init__(self, source: str | Path, field: str, expected: str, got: object = None) -> None:
        self.source, self.field, self.expected, self.got = str(source), field, expected, got
        got_part = "" if got is None else f", got {got!r}"
        super().__init__(f"{source}: field '{field}': expected {expected}{got_part}")

    def __reduce__(self) -> tuple[type[ConfigError], tuple[str, str, str, object]]:
        # rebuilt from its parts, so that it crosses from a worker process unchanged
        return (ConfigError, (self.source, self.field, self.expected, self.got))


class ScenarioError(UetaError):
    """A scenario or network file is missing, malformed or inconsistent."""


class SimulationError(UetaError):
    """SUMO (or one of its tools) failed to run or produced unusable output."""
