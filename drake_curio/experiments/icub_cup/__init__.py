"""The iCub-cup world of seed 002 (CCSA): the Task-Relevant Roadmap
(:mod:`.roadmap`), and the world and perception built on it."""
