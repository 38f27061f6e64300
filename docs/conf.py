"""Sphinx configuration of the drake_curio documentation (``make docs``).

Sphinx, because the docstrings are reStructuredText with Python-domain roles
(:class:, :meth:, :func:, :mod:) that autodoc resolves into links; MyST reads
the Markdown pages (architecture, results, reliability, cluster) unchanged;
the tutorials are executed cell by cell and rendered with their outputs by
the local extension ``_ext/tutorials.py``.  ``make docs`` builds with
warnings as errors and nitpicky references, so a broken reference fails."""

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "_ext"))

project = "drake_curio"
author = "the drake_curio developers"
copyright = "the drake_curio developers, BSD-3-Clause"
extensions = ["sphinx.ext.autodoc", "sphinx.ext.autosummary", "sphinx.ext.napoleon", "sphinx.ext.viewcode",
              "myst_parser", "tutorials", "docstrings"]
source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
root_doc = "index"
exclude_patterns = ["_build", "_generated/**/out", "results/*.py"]
templates_path = ["_templates"]
html_theme = "furo"
html_title = "drake_curio"
myst_heading_anchors = 3
autosummary_generate = True
autosummary_imported_members = False
autodoc_default_options = {"members": True, "undoc-members": True, "show-inheritance": True}
autodoc_member_order = "bysource"
autodoc_typehints = "description"
autodoc_inherit_docstrings = False  # a subclass of scikit-learn's would show its docstrings, and their references
nitpicky = True
# What lies outside this project has no inventory here (the build reads no network): its names stay plain text.
nitpick_ignore_regex = [(r"py:.*", r"(numpy|np|pathlib|pydrake|collections|os|sklearn|scipy|dataclasses|typing|"
                                   r"matplotlib|concurrent|subprocess|argparse|hashlib|io|json)(\..*)?"),
                        (r"py:class", r"(Path|RigidTransform|Diagram|Context|LeafSystem|ndarray|Any|Callable)"),
                        # a private base class, and the quoted fragments autodoc makes of a dataclass's
                        # postponed annotations ('tuple[int, float] | None'): nothing to link to
                        (r"py:class", r"(.*\._[A-Za-z]\w*|'.*|.*')"),
                        # the union Box | Discrete, documented as data (a class reference cannot name it)
                        (r"py:class", r"(drake_curio\.learning\.spaces\.)?Space")]

napoleon_google_docstring = False
napoleon_numpy_docstring = False
