"""Left-handed signing: a mirrored pose's joints are the mirror image (x → −x) of the original's."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from motion_support import synthetic_skeleton

from signtrans import rotation
from signtrans.character.kinematics import joint_positions
from signtrans.errors import ModelError
from signtrans.motion.mirror import mirror_permutation, mirror_poses

ANNA = Path(__file__).resolve().parents[1] / "models" / "anna" / "anna.cfg"
FLIP = np.array([-1.0, 1.0, 1.0])


@pytest.fixture(scope="module")
def anna():
    if not ANNA.exists():
        pytest.skip("the bundled avatar models/anna is not there")
    from signtrans.character.cal3d import load_model

    return load_model(ANNA).skeleton


def _mirror_error(skeleton, poses):
    joints = joint_positions(skeleton, poses)
    mirrored = joint_positions(skeleton, mirror_poses(poses, skeleton))
    perm = mirror_permutation(skeleton)
    return np.abs(mirrored[..., perm, :] * FLIP - joints).max()


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_synthetic_mirror_image(seed):
    sk = synthetic_skeleton()
    rng = np.random.default_rng(seed)
    poses = rotation.normalize(rng.normal(size=(4, len(sk), 4)))
    assert _mirror_error(sk, poses) < 1e-6
    assert np.array_equal(mirror_poses(mirror_poses(poses, sk), sk), poses)


def test_mirror_test_can_fail_on_an_asymmetric_skeleton():
    sk = synthetic_skeleton(asymmetric=True)
    poses = rotation.normalize(np.random.default_rng(3).normal(size=(2, len(sk), 4)))
    assert _mirror_error(sk, poses) > 1e-3


def test_anna_mirror_image(anna):
    rng = np.random.default_rng(7)
    poses = rotation.normalize(rng.normal(size=(8, len(anna), 4)))
    assert _mirror_error(anna, poses) < 1e-6
    # an anatomical pose too: right arm raised and bent, left at rest
    from signtrans.character.anatomy import anatomical_rotation

    pose = rotation.identity(len(anna))
    for bone, angles in {"PPaze": (70, 20, 10), "PPredlokti": (90, 0, 40),
                         "PZapesti": (20, 10, 0), "PUKazovacekA": (45, 5, 0)}.items():
        pose[anna.index(bone)] = anatomical_rotation(bone, *angles)
    assert _mirror_error(anna, pose) < 1e-6


def test_missing_counterpart_is_an_error():
    from signtrans.character.model import Skeleton

    sk = synthetic_skeleton()
    keep = [i for i, n in enumerate(sk.names) if n != "LMalicekC"]
    lopsided = Skeleton(tuple(sk.names[i] for i in keep), sk.parents[keep], (),
                        sk.translation[keep], sk.rotation[keep], sk.inv_bind_translation[keep],
                        sk.inv_bind_rotation[keep])
    with pytest.raises(ModelError, match="LMalicekC"):
        mirror_permutation(lopsided)
