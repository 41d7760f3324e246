"""Shared library of the replication repository: no paper-specific constants live here."""
