"""The check: the seed's printed equations and claims against flexmex's own derivation.

Each submodule exposes ``checks(context) -> list[Finding]``; :func:`run` collects them.
Nothing imports this package but the CLI and the tests (one-way data flow).
"""
