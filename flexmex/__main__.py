"""``python -m flexmex`` is the ``flexmex`` command."""
from flexmex.runtime.cli import run

run()
