"""fibrepro: a literate replication of Cong Zhang's thesis *Modeling of Flexible Fiber
Motion and Prediction of Material Properties* (Baylor University).

Modules and subpackages
-----------------------
flow, jeffery, buckling
    Simple shear kinematics, Jeffery's equation for rigid fibres (exact solution, orbit
    constant, period) and the critical buckle aspect ratio of Eq. 3.1.
micromechanics
    Unidirectional lamina stiffness (Tandon-Weng, Mori-Tanaka from tensors), wavy-fiber
    constants (Hsiao-Daniel) and the tensor algebra they need (Voigt/Mandel, rotation).
figures
    One module per thesis figure: ``compute`` builds the artifact, ``render`` draws it.
"""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("fibrepro")
except PackageNotFoundError:  # running from a source tree that was never installed
    __version__ = "0.0.0+unknown"

__all__ = ["__version__"]
