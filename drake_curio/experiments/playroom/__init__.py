"""The playroom (seed 004, Intelligent Adaptive Curiosity): a mobile robot, a room and a toy."""
