"""The iCub and the five toys (seed 000, SGIM-ACTS): learning to recognise objects by manipulating them."""
