"""drake_curio: curiosity-driven and socially guided robot learners on Drake.

Layers (docs/architecture.md): ``learning`` (numpy/scipy only), ``systems``
(Drake LeafSystems), ``scenes`` (models and station diagrams),
``experiments`` and ``runner``, and the ``drake-curio`` command (``cli``).
"""

__version__ = "0.1.0"
