"""systems layer (see docs/architecture.md)."""
