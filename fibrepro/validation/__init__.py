"""The rod chain measured against the continuum reference of :mod:`fibrepro.elastica`.

mapping
    The chain's drag per length, bending stiffness and ``mu`` (thesis Eqs. 2.73-2.75).
growth
    Seeded runs of either variant in planar extension and the fitted bending-mode rate.
"""
