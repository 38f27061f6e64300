"""Seed 003: a 6-DOF arm learns to cast a fishing line, alone or helped by five demonstrators."""
