"""Macroscopic orientation models: closures of a4, tensor equations for a2, their fits.

* :mod:`.states`: the isotropic, planar-random and aligned a2 and a4, and input checks;
* :mod:`.closures`: a4 from a2 (linear, quadratic, hybrid, IBOF, ORF, exact for
  Jeffery);
* :mod:`.tensor_models`: Jeffery, Folgar-Tucker, RSC and Strautins-Latz rates, one
  integrate adapter;
* :mod:`.fitting`: model parameters fitted to an ensemble's a2;
* :mod:`.closure_test`: a closure against a finite sample's a4 and that sample's noise.
"""
