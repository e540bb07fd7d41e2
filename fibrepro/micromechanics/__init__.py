"""Micromechanics of the unidirectional lamina, straight and wavy.

Modules
-------
voigt
    Voigt / Mandel forms of fourth-order tensors, rotation, isotropic stiffness.
eshelby
    Eshelby tensor of a spheroid, any aspect ratio > 0 (thesis Eq. 2.116-2.117).
eshelby_alternatives
    Mura's quadrature for a general ellipsoid; the printed-text variants of Eq. 2.116.
tandon_weng
    Tandon-Weng lamina constants (thesis Eq. 2.106-2.115).
mori_tanaka
    Mori-Tanaka stiffness from tensors (thesis Eq. 2.95, 2.99, 2.105).
hsiao_daniel
    Hsiao-Daniel wavy-fibre constants (thesis Eq. 4.8-4.10).
hsiao_daniel_alternatives
    The same slice average done numerically; the printed-text variants of Eq. 4.8.

Conventions: fibre axis x1; Voigt order 11, 22, 33, 23, 13, 12; Voigt stiffness acts on
engineering shear strains (see :mod:`fibrepro.micromechanics.voigt`).
"""

from .eshelby import EshelbyComponents, eshelby_components, eshelby_tensor, spheroid_g
from .eshelby_alternatives import eshelby_tensor_mura, mura_integrals
from .hsiao_daniel import (
    WavinessIntegrals,
    WavyConstants,
    hsiao_daniel_constants,
    orthotropic_compliance,
    orthotropic_constants,
    waviness_from_amplitude,
    waviness_integrals,
    wavy_compliance,
    wavy_stiffness,
)
from .hsiao_daniel_alternatives import wavy_compliance_numerical
from .mori_tanaka import (
    engineering_constants_transverse,
    mori_tanaka_constants,
    mori_tanaka_stiffness,
)
from .tandon_weng import (
    Constituents,
    LaminaConstants,
    tandon_weng_constants,
    transversely_isotropic_compliance,
    transversely_isotropic_stiffness,
)
from .voigt import (
    isotropic_stiffness,
    lame,
    mandel_rotation,
    mandel_to_tensor,
    mandel_to_voigt,
    rotate_tensor4,
    rotate_voigt,
    tensor_to_mandel,
    tensor_to_voigt,
    voigt_to_mandel,
    voigt_to_tensor,
)

__all__ = [
    "Constituents",
    "EshelbyComponents",
    "LaminaConstants",
    "WavinessIntegrals",
    "WavyConstants",
    "engineering_constants_transverse",
    "eshelby_components",
    "eshelby_tensor",
    "eshelby_tensor_mura",
    "hsiao_daniel_constants",
    "isotropic_stiffness",
    "lame",
    "mandel_rotation",
    "mandel_to_tensor",
    "mandel_to_voigt",
    "mori_tanaka_constants",
    "mori_tanaka_stiffness",
    "mura_integrals",
    "orthotropic_compliance",
    "orthotropic_constants",
    "rotate_tensor4",
    "rotate_voigt",
    "spheroid_g",
    "tandon_weng_constants",
    "tensor_to_mandel",
    "tensor_to_voigt",
    "transversely_isotropic_compliance",
    "transversely_isotropic_stiffness",
    "voigt_to_mandel",
    "voigt_to_tensor",
    "waviness_from_amplitude",
    "waviness_integrals",
    "wavy_compliance",
    "wavy_compliance_numerical",
    "wavy_stiffness",
]
