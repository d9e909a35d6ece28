"""Stage 4: the avatar (skeleton, skinned mesh, materials), kinematics and CPU skinning."""
