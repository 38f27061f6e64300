"""planar-arm: the 3-joint planar arm of the field's standard example."""
