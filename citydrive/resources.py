"""Where the project's data folders (`cars/`, `networks/`) are, in a checkout or installed."""

from __future__ import annotations

from importlib import util
from pathlib import Path

_CHECKOUT_ROOT = Path(__file__).resolve().parents[1]


def data_folder(name: str) -> Path:
    """The folder `name` (``cars`` or ``networks``) of the repository.

    In a source checkout that is the top-level folder itself; an installed citydrive carries
    the same files as the package ``citydrive._<name>``.
    """
    in_checkout = _CHECKOUT_ROOT / name
    if in_checkout.is_dir() and (_CHECKOUT_ROOT / "pyproject.toml").is_file():
        return in_checkout
    # The data packages have no __init__.py: they are namespace packages, whose
    # importlib.resources path is not a plain directory, so ask the import system.
    spec = util.find_spec(f"citydrive._{name}")
    if spec is None or not spec.submodule_search_locations:
        raise FileNotFoundError(f"citydrive is installed without its {name} folder")
    return Path(next(iter(spec.submodule_search_locations)))
