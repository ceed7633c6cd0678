"""Subcommands of `lirs`; each module defines register(subparsers)."""
