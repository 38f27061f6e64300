"""Learners: numpy, scipy and scikit-learn only; this package never imports pydrake."""
