"""The one build setting pyproject.toml cannot state: the packages are those found under backend/ plus the
repository's data/ and frontend/ folders, shipped as pathogait.data and pathogait.frontend (mapped in
pyproject's package-dir, so the folders stay where they are and no package list goes stale)."""

from setuptools import find_packages, setup

setup(packages=find_packages("backend") + ["pathogait.data", "pathogait.frontend"])
