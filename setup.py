"""Packaging: the repository's folders mapped into the one import package ``flexmex``.

The design keeps the folders ``derive/`` (the symbolic side), ``runtime/`` (the numeric side),
``templates/`` (jinja2 templates), ``generated/`` (the committed reference models) and
``configs/`` (their spacecraft files) at the top of the repository. An installed flexmex holds
them as ``flexmex/derive``, ``flexmex/runtime``, ... inside one package, so it installs a single
top-level import name. (In a checkout, ``flexmex/__init__.py`` finds the folders beside it.)
Everything else (metadata, dependencies, the ``flexmex`` command) is in pyproject.toml.
"""
from setuptools import find_packages, setup

CODE = ("derive", "runtime")
DATA = {"templates": ["*.j2"],
        "generated": ["*/*"],                     # generated/<name>/<files>: the reference models
        "configs": ["*.toml"]}

packages, package_dir = ["flexmex"], {"flexmex": "flexmex"}
for part in CODE:
    package_dir[f"flexmex.{part}"] = part
    packages += [f"flexmex.{pkg}" for pkg in sorted(find_packages(include=[part, f"{part}.*"]))]
for part in DATA:
    package_dir[f"flexmex.{part}"] = part
    packages.append(f"flexmex.{part}")

package_data = {f"flexmex.{part}": globs for part, globs in DATA.items()}
package_data["flexmex.runtime"] = ["csrc/*.c", "csrc/*.h", "csrc/*/*.c", "csrc/*/*.h"]   # compiled with each model

setup(packages=packages, package_dir=package_dir, package_data=package_data, include_package_data=False)
