"""Index conventions, conversions and rotations of fibrepro.micromechanics.voigt."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from fibrepro.micromechanics import voigt as vg

PROPERTY = settings(max_examples=40, deadline=None)
seeds = st.integers(min_value=0, max_value=2**32 - 1)


def symmetric_tensor(rng: np.random.Generator) -> np.ndarray:
    """A tensor with minor and major symmetry whose 21 independent entries all differ."""
    T = rng.standard_normal((3, 3, 3, 3))
    T = T + T.transpose(1, 0, 2, 3)
    T = T + T.transpose(0, 1, 3, 2)
    return T + T.transpose(2, 3, 0, 1)


def spd_voigt(rng: np.random.Generator) -> np.ndarray:
    B = rng.standard_normal((6, 6))
    return B @ B.T + 6.0 * np.eye(6)


def random_rotation(rng: np.random.Generator) -> np.ndarray:
    return Rotation.random(random_state=rng).as_matrix()


Q90_X3 = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])

# every Voigt slot and the tensor index pair it must hold (order 11, 22, 33, 23, 13, 12)
SLOTS = [(0, 0), (1, 1), (2, 2), (1, 2), (0, 2), (0, 1)]


class TestIndexConvention:
    def test_independent_entries_are_distinct(self) -> None:
        T = symmetric_tensor(np.random.default_rng(1))
        C = vg.tensor_to_voigt(T)
        upper = C[np.triu_indices(6)]
        assert len(np.unique(np.round(upper, 12))) == 21

    @pytest.mark.parametrize("row", range(6))
    @pytest.mark.parametrize("col", range(6))
    def test_every_stiffness_slot(self, row: int, col: int) -> None:
        T = symmetric_tensor(np.random.default_rng(2))
        C = vg.tensor_to_voigt(T, "stiffness")
        (i, j), (k, m) = SLOTS[row], SLOTS[col]
        assert C[row, col] == T[i, j, k, m]
        assert C[row, col] == T[j, i, m, k]

    def test_named_slots(self) -> None:
        T = symmetric_tensor(np.random.default_rng(3))
        C = vg.tensor_to_voigt(T)
        assert C[0, 1] == T[0, 0, 1, 1]  # C12 = C1122, not C1111
        assert C[3, 3] == T[1, 2, 1, 2]  # C44 = C2323
        assert C[4, 4] == T[0, 2, 0, 2]  # C55 = C1313
        assert C[5, 5] == T[0, 1, 0, 1]  # C66 = C1212
        assert C[3, 5] == T[1, 2, 0, 1]  # C46 = C2312
        assert C[0, 3] == T[0, 0, 1, 2]  # C14 = C1123
        assert C[2, 4] == T[2, 2, 0, 2]  # C35 = C3313

    def test_compliance_factors(self) -> None:
        T = symmetric_tensor(np.random.default_rng(4))
        S = vg.tensor_to_voigt(T, "compliance")
        assert S[0, 1] == T[0, 0, 1, 1]
        assert S[0, 3] == 2.0 * T[0, 0, 1, 2]
        assert S[4, 1] == 2.0 * T[0, 2, 1, 1]
        assert S[3, 3] == 4.0 * T[1, 2, 1, 2]
        assert S[3, 5] == 4.0 * T[1, 2, 0, 1]

    def test_tensor_from_voigt_has_minor_and_major_symmetry(self) -> None:
        C = spd_voigt(np.random.default_rng(5))
        for kind in ("stiffness", "compliance"):
            T = vg.voigt_to_tensor(C, kind)
            np.testing.assert_array_equal(T, T.transpose(1, 0, 2, 3))
            np.testing.assert_array_equal(T, T.transpose(0, 1, 3, 2))
            np.testing.assert_array_equal(T, T.transpose(2, 3, 0, 1))

    def test_isotropic_lamina_convention(self) -> None:
        """C44 = mu on engineering strain; S44 = 1/mu; S = inv(C) in Voigt form."""
        E, nu = 2.5, 0.3
        lam, mu = vg.lame(E, nu)
        C = vg.isotropic_stiffness(E, nu)
        assert C[0, 0] == pytest.approx(lam + 2 * mu)
        assert C[0, 1] == pytest.approx(lam)
        np.testing.assert_allclose(np.diag(C)[3:], mu)
        S = np.linalg.inv(C)
        assert S[0, 0] == pytest.approx(1 / E)
        assert S[0, 1] == pytest.approx(-nu / E)
        np.testing.assert_allclose(np.diag(S)[3:], 1 / mu)
        # the compliance tensor built from Voigt S is the tensor inverse of that from C
        ST = vg.voigt_to_tensor(S, "compliance")
        CT = vg.voigt_to_tensor(C, "stiffness")
        eye_sym = 0.5 * (
            np.einsum("ik,jl->ijkl", np.eye(3), np.eye(3))
            + np.einsum("il,jk->ijkl", np.eye(3), np.eye(3))
        )
        np.testing.assert_allclose(np.einsum("ijmn,mnkl->ijkl", CT, ST), eye_sym, atol=1e-14)

    def test_lame_values(self) -> None:
        lam, mu = vg.lame(1.0, 0.25)
        assert lam == pytest.approx(0.4)
        assert mu == pytest.approx(0.4)

    def test_bad_kind(self) -> None:
        with pytest.raises(ValueError, match="kind"):
            vg.tensor_to_voigt(np.zeros((3, 3, 3, 3)), kind="stress")  # type: ignore[arg-type]


class TestRoundTrips:
    @PROPERTY
    @given(seeds)
    def test_voigt_tensor_voigt(self, seed: int) -> None:
        C = spd_voigt(np.random.default_rng(seed))
        for kind in ("stiffness", "compliance"):
            np.testing.assert_allclose(vg.tensor_to_voigt(vg.voigt_to_tensor(C, kind), kind), C)
            np.testing.assert_allclose(vg.mandel_to_voigt(vg.voigt_to_mandel(C, kind), kind), C)

    @PROPERTY
    @given(seeds)
    def test_tensor_mandel_tensor(self, seed: int) -> None:
        T = symmetric_tensor(np.random.default_rng(seed))
        np.testing.assert_allclose(vg.mandel_to_tensor(vg.tensor_to_mandel(T)), T)

    def test_mandel_equals_voigt_route(self) -> None:
        rng = np.random.default_rng(6)
        C = spd_voigt(rng)
        for kind in ("stiffness", "compliance"):
            np.testing.assert_allclose(
                vg.voigt_to_mandel(C, kind), vg.tensor_to_mandel(vg.voigt_to_tensor(C, kind))
            )

    @PROPERTY
    @given(seeds)
    def test_mandel_inverse_is_tensor_inverse(self, seed: int) -> None:
        """inv in Mandel form == Voigt compliance of the inverse stiffness."""
        C = spd_voigt(np.random.default_rng(seed))
        S_voigt = np.linalg.inv(C)
        S_mandel = np.linalg.inv(vg.voigt_to_mandel(C, "stiffness"))
        np.testing.assert_allclose(vg.mandel_to_voigt(S_mandel, "compliance"), S_voigt)

    def test_stack(self) -> None:
        rng = np.random.default_rng(7)
        C = np.stack([spd_voigt(rng) for _ in range(4)]).reshape(2, 2, 6, 6)
        T = vg.voigt_to_tensor(C)
        assert T.shape == (2, 2, 3, 3, 3, 3)
        np.testing.assert_allclose(vg.tensor_to_voigt(T), C)


class TestRotation:
    def test_90_degrees_about_x3(self) -> None:
        C = spd_voigt(np.random.default_rng(8))
        for method in ("mandel", "tensor"):
            Cr = vg.rotate_voigt(C, Q90_X3, method=method)
            assert Cr[0, 0] == pytest.approx(C[1, 1])
            assert Cr[1, 1] == pytest.approx(C[0, 0])
            assert Cr[3, 3] == pytest.approx(C[4, 4])
            assert Cr[4, 4] == pytest.approx(C[3, 3])
            assert Cr[2, 2] == pytest.approx(C[2, 2])
            assert Cr[5, 5] == pytest.approx(C[5, 5])

    def test_90_degrees_tensor_definition(self) -> None:
        T = symmetric_tensor(np.random.default_rng(9))
        Tr = vg.rotate_tensor4(T, Q90_X3)
        # x1' = x2, so T'_1111 = T_2222; T'_1113 = Q11..: x1 -> x2, x3 -> x3
        assert Tr[0, 0, 0, 0] == pytest.approx(T[1, 1, 1, 1])
        assert Tr[0, 0, 0, 2] == pytest.approx(-T[1, 1, 1, 2])  # one minus sign from Q12 = -1

    @PROPERTY
    @given(seeds)
    def test_both_methods_agree(self, seed: int) -> None:
        rng = np.random.default_rng(seed)
        C, Q = spd_voigt(rng), random_rotation(rng)
        for kind in ("stiffness", "compliance"):
            np.testing.assert_allclose(
                vg.rotate_voigt(C, Q, kind, method="mandel"),
                vg.rotate_voigt(C, Q, kind, method="tensor"),
                rtol=1e-12,
                atol=1e-12 * np.abs(C).max(),
            )

    @PROPERTY
    @given(seeds)
    def test_mandel_rotation_is_orthogonal(self, seed: int) -> None:
        R = vg.mandel_rotation(random_rotation(np.random.default_rng(seed)))
        np.testing.assert_allclose(R @ R.T, np.eye(6), atol=1e-14)

    @PROPERTY
    @given(seeds)
    def test_rotate_back_is_identity(self, seed: int) -> None:
        rng = np.random.default_rng(seed)
        C, Q = spd_voigt(rng), random_rotation(rng)
        np.testing.assert_allclose(vg.rotate_voigt(vg.rotate_voigt(C, Q), Q.T), C, atol=1e-12)
        T = symmetric_tensor(rng)
        np.testing.assert_allclose(vg.rotate_tensor4(vg.rotate_tensor4(T, Q), Q.T), T, atol=1e-12)

    @PROPERTY
    @given(seeds)
    def test_composition(self, seed: int) -> None:
        rng = np.random.default_rng(seed)
        C, Q1, Q2 = spd_voigt(rng), random_rotation(rng), random_rotation(rng)
        np.testing.assert_allclose(
            vg.rotate_voigt(vg.rotate_voigt(C, Q1), Q2), vg.rotate_voigt(C, Q2 @ Q1), atol=1e-11
        )
        T = symmetric_tensor(rng)
        np.testing.assert_allclose(
            vg.rotate_tensor4(vg.rotate_tensor4(T, Q1), Q2), vg.rotate_tensor4(T, Q2 @ Q1),
            atol=1e-11,
        )

    @PROPERTY
    @given(seeds)
    def test_isotropic_invariant(self, seed: int) -> None:
        Q = random_rotation(np.random.default_rng(seed))
        C = vg.isotropic_stiffness(3.0, 0.27)
        for method in ("mandel", "tensor"):
            np.testing.assert_allclose(vg.rotate_voigt(C, Q, method=method), C, atol=1e-13)

    @PROPERTY
    @given(seeds)
    def test_eigenvalues_preserved(self, seed: int) -> None:
        rng = np.random.default_rng(seed)
        C, Q = spd_voigt(rng), random_rotation(rng)
        before = np.linalg.eigvalsh(vg.voigt_to_mandel(C))
        after = np.linalg.eigvalsh(vg.voigt_to_mandel(vg.rotate_voigt(C, Q)))
        np.testing.assert_allclose(after, before, rtol=1e-12)

    @PROPERTY
    @given(seeds)
    def test_compliance_consistent(self, seed: int) -> None:
        """S_rot = inv(C_rot): rotating the compliance equals inverting the rotated stiffness."""
        rng = np.random.default_rng(seed)
        C, Q = spd_voigt(rng), random_rotation(rng)
        S = np.linalg.inv(C)
        np.testing.assert_allclose(
            vg.rotate_voigt(S, Q, kind="compliance"), np.linalg.inv(vg.rotate_voigt(C, Q)),
            atol=1e-12,
        )

    def test_stacked_rotations(self) -> None:
        rng = np.random.default_rng(10)
        C = spd_voigt(rng)
        Qs = Rotation.random(5, random_state=rng).as_matrix()
        stacked = vg.rotate_voigt(C, Qs)
        for k in range(5):
            np.testing.assert_allclose(stacked[k], vg.rotate_voigt(C, Qs[k]))
