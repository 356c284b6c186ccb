"""Exception types raised at the boundary of ctlib."""

from __future__ import annotations


class ParameterError(ValueError):
    """A parameter, data entry or input geometry is invalid.

    The message always names the offending field, the value received and what is allowed,
    so a user can fix the input without reading the code.
    """


class DataFileError(ValueError):
    """A bundled or user-supplied data file is missing, malformed or incomplete."""
